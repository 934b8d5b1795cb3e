*KEYWORD
$ A quarter model: a 4 x 4 x 3 mm MAT_003 steel SPH striker at 400 m/s on a 12 x 12 x 4 mm
$ elastic SPH target, cut by the symmetry planes x = 0 and y = 0. Renormalised FORM 1,
$ artificial viscosity on, neighbour search every 3 cycles: a small deck that runs every
$ SPH path, for the restart and thread tests.
*PARAMETER
R ENDT    0.02
R VEL     400.0
*CONTROL_TERMINATION
     &ENDT
*CONTROL_SPH
$     NCBS     BOXID        DT      IDIM   NMNEIGH      FORM     START      MAXV
         3         0     1e+20         3       150         1       0.0    2000.0
*DATABASE_GLSTAT
    0.0001
*DATABASE_MATSUM
    0.0002
*DATABASE_NODOUT
    0.0001
*DATABASE_HISTORY_NODE
         1      1001      1009
*PART
target
         1         1         1
*SECTION_SPH
         1       1.2
*MAT_ELASTIC
         1   7.85e-6     210.0       0.3
*PART
striker
         2         2         2         0         2
*SECTION_SPH
         2       1.2
*HOURGLASS
         2         0       0.0         0       1.5       1.0
*MAT_PLASTIC_KINEMATIC
         2   7.85e-6     210.0       0.3      0.50       2.0       1.0
*BOUNDARY_SPH_SYMMETRY_PLANE
       0.0       0.0       0.0       1.0       0.0       0.0
*BOUNDARY_SPH_SYMMETRY_PLANE
       0.0       0.0       0.0       0.0       1.0       0.0
*SET_NODE_LIST_GENERATE
         1
      1001      1012
*INITIAL_VELOCITY
         1
       0.0       0.0     -&VEL
*INCLUDE
sph_strike_mesh.k
*END
