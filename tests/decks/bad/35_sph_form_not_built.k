*KEYWORD
*NODE
       1             0.0             0.0             0.0
       2             1.0             0.0             0.0
       3             1.0             1.0             0.0
       4             0.0             1.0             0.0
       5             0.0             0.0             1.0
       6             1.0             0.0             1.0
       7             1.0             1.0             1.0
       8             0.0             1.0             1.0
     101             2.0             0.0             0.0
     102             3.0             0.0             0.0
     103             2.0             1.0             0.0
     104             3.0             1.0             0.0
*ELEMENT_SOLID
       1       1       1       2       3       4       5       6       7       8
*PART
cube
         1         1         1
core
         2         2         1
*SECTION_SOLID
         1         1
*MAT_ELASTIC
         1   7.85e-6     210.0       0.3
*CONTROL_TERMINATION
      0.01
*ELEMENT_SPH
     101       2         7.85e-6     104
*SECTION_SPH
         2
*CONTROL_SPH
$     ncbs     boxid        dt      idim   nmneigh      form     start      maxv
         1         0    1.0e20         3       150         9
*END
