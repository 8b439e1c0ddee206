(a loop that never ends: an error at the loop, not a hang)
#1 = 0
o100 while [1]
  #1 = [#1 + 1]
  G1 X[#1 MOD 10] F100
o100 endwhile
M2
