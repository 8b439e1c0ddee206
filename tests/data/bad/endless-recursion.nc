(a subroutine that calls itself for ever)
o<down> sub
  G1 X#1 F100
  o<down> call [#1 + 1]
o<down> endsub
o<down> call [0]
M2
