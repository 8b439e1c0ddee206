(tool length offsets: M6 applies the length, G43 H, G43, G43.1, G49, G43 H0 = the tool in the spindle; tools 1 = 10 mm, 2 = 25.5 mm)
G21 G90
T1 M6
G43 H2
G49
G43
T2
G43.1 Z5
M6
T3 M6
G20 G43.1 Z1
G43 H0
M2
