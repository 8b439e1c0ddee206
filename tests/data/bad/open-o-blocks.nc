G0 Z400
o100 if [1]
  G1 X1 F100
o101 while [0]
M2
