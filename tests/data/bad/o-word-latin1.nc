o100 sub (é)
o100 sub é
o100 endsub
M2
