~VERSION INFORMATION
 VERS.                 2.0 :   CWLS LOG ASCII STANDARD - VERSION 2.0
 WRAP.                  NO :   ONE LINE PER DEPTH STEP
~WELL INFORMATION
#MNEM.UNIT       DATA                 DESCRIPTION
#----.----  ----------------  ---------------------------
 STRT.FT          9800.0000 :  START DEPTH
 STOP.FT         10400.0000 :  STOP DEPTH
 STEP.FT           200.0000 :  STEP
 NULL.             -999.25  :  NULL VALUE
 COMP.         SYNTHETIC CO :  COMPANY
 WELL.         SYNTH-1      :  WELL
 DATE.         2026-01-15   :  LOG DATE (time 12:30 in the description)
~CURVE INFORMATION
#MNEM.UNIT      API CODE       CURVE DESCRIPTION
 DEPT.FT                    :  1  MEASURED DEPTH
HKLA.TON                   :  2  HOOK LOAD: AVERAGE
 WOB .KLBF                  :  3  WEIGHT ON BIT
 SPPA.PSI                   :  4  STANDPIPE PRESSURE
~PARAMETER INFORMATION
 MDEN.PPG             10.0  :  MUD DENSITY
~OTHER
 Synthetic slack-off hook loads for the reader tests (not model output).
~A  DEPT      HKLD     WOB      SPPA
 9800.0    112.40    0.00   2950.0
10000.0    110.85    0.00   2960.0
10200.0   -999.25    0.00   2975.0
10400.0    107.90 -999.25   2990.0
