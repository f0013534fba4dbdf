~Version
 VERS.   1.2 : CWLS LAS 1.2
 WRAP.   YES : multiple lines per step
~Well
 STRT.S   0.0 : start
 STOP.S   2.0 : stop
 STEP.S   1.0 : step
 NULL.   -999 : null
~Curve
 ETIM.S     : elapsed time
 HKLD.KN    : hook load
 BDEP.M     : bit depth (not a recognised depth mnemonic)
~A
0.0
 401.5 3778.1
1.0
 -999 3778.1
2.0
 398.5 3778.1
