*KEYWORD
$ The generated scene at small scale: a quarter plate (crater mesh plate --size 120x120x20
$ --core 24 --hex 2: a 12 x 12 x 20 mm SPH core of 1 mm particles tied to 2 mm hexahedra, 42 MPa
$ CSCM concrete) under the default quarter 8 mm rigid hex sphere (crater mesh projectile
$ --spc no: an O-grid 0.5 mm above the face, held by *MAT_RIGID's CON1/CON2) at 1000 m/s.
$ Both meshes are *INCLUDEd by their cache names, so reading the deck makes them beside it
$ when they are missing (tests/verification/test_mesh_scene.cpp runs it 100 cycles and wants
$ no warning).
*PARAMETER
R VEL     1000.0
I NCYC    100
*CONTROL_TERMINATION
$   ENDTIM    ENDCYC
       1.0     &NCYC
*CONTROL_SPH
$     NCBS     BOXID        DT      IDIM   NMNEIGH      FORM     START      MAXV
         1         0     1e+20         3       150         1       0.0    2200.0
*DATABASE_GLSTAT
    0.0005
*DATABASE_RBDOUT
    0.0005
*SECTION_SOLID
         1         1
*SECTION_SPH
         2       1.2
*SECTION_SOLID
         3         1
*MAT_CSCM_CONCRETE
$      MID        RO     NPLOT     INCRE     IRATE     ERODE     RECOV   ITRETRC
         1    2.3e-6         1       0.0         0       0.0       0.0         0
$     PRED
       0.0
$      FPC      DAGG     UNITS
     0.042       8.0         0
*MAT_RIGID
$      MID        RO         E        PR
         3   7.83e-6     210.0       0.3
$      CMO      CON1      CON2
$ the quarter sphere moves along z only (its symmetry planes hold the rest)
       1.0       4.0       7.0
*INITIAL_VELOCITY_GENERATION
$       ID      STYP     OMEGA        VX        VY        VZ
         3         2       0.0       0.0       0.0     -&VEL
       0.0       0.0       0.0       0.0       0.0       1.0
*CONTACT_TIED_NODES_TO_SURFACE_CONSTRAINED_OFFSET_ID
         1core to far field
$     SSID      MSID     SSTYP     MSTYP
         1         1         4         0

$      SFS       SFM       SST
       1.0       1.0      -0.6
*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID
         2sphere on core
$     SSID      MSID     SSTYP     MSTYP
         2         3         3         3


$     SOFT
         1
*INCLUDE
plate_size=120x120x20_core=24_hex=2_15560719.k
*INCLUDE
projectile_spc=no_21d7454b.k
*END
