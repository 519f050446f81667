$ A 1-hex box in large field (16 columns): GRID* continued by named markers
$ (*G1), by a bare '*', and by a blank marker; CHEXA* over three lines.
BEGIN BULK
GRID*   1                               0.0             0.0             *G1     
*G1     -1.23456789E+02 
GRID*   2                               1.0             0.0             *G2     
*G2     -1.23456789E+02 
GRID*   3                               1.0             1.0             *G3     
*G3     -1.23456789E+02 
GRID*   4                               0.0             1.0             *G4     
*G4     -1.23456789E+02 
GRID*   5                               0.0             0.0             *       
*       0.0             
GRID*   6                               1.0             0.0             *       
*       0.0             
GRID*   7                               1.0             1.0             
        0.0             
GRID*   8                               0.0             1.0             
        0.0             
CHEXA*  1               1               1               2               *H1     
*H1     3               4               5               6               *H2     
*H2     7               8               
ENDDATA
