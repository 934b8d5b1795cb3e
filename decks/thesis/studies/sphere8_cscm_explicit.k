*KEYWORD
*TITLE
Side study: sphere8_quarter.k with an explicit *MAT_CSCM whose knobs are parameters
$ decks/thesis/sphere8_quarter.k with its *MAT_CSCM_CONCRETE replaced by the explicit *MAT_CSCM
$ that `crater material cscm --fpc 42 --dagg 8` writes (UNITS 0), with the knobs the side
$ studies turn (decks/thesis/VALIDATION.md, "Side studies") as parameters; their defaults are
$ the generated values, so that as written it is sphere8_quarter.k's concrete to the card's
$ eight digits (the demo's 2 mm shot stops at 18.3 mm with the generated card and at 18.5 mm
$ with this one: the shot's sensitivity to the last digits).
$ - GFSCALE scales the fracture energies GFC, GFT and GFS. The damage law's softening rates
$   depend on the fracture energy and the point's length only through Gf / l
$   (src/materials/cscm/README.md, "Damage"), so GFSCALE = 2 at 2 mm particles regularises them
$   as 1 mm particles are, 0.5 at 1 mm as 2 mm particles are, and 1e6 leaves no softening.
$ - ALPHA, THETA, LAMDA: the compression meridian Ff = ALPHA - LAMDA exp(-BETA I1) + THETA I1
$   (THETA = LAMDA = 0: a strength that does not grow with pressure).
$ - XD: the cap's initial position X0 (10 GPa puts it beyond any pressure of the shot).
$ For example, the 1 mm shot regularised as a 2 mm one:
$   crater run decks/thesis/studies/sphere8_cscm_explicit.k --set SPACING=1 --set GFSCALE=0.5 \
$     --set SIZE=160x160x50 --set CORE=56 --set LCTM=0
*PARAMETER
$ impact velocity (m/s), particle spacing (mm), density, the fracture energies' scale (the
$ concrete's f'c 42 MPa and aggregate 8 mm are in the explicit card)
R VEL     1000.0
R SPACING 2.0
R RHO     2.3e-6
R GFSCALE 1.0
$ the compression meridian (GPa, -, GPa) and the cap's initial position (GPa), as generated
R ALPHA   0.01572564
R THETA   0.33622042
R LAMDA   0.0105
R XD      0.09724013
$ CSCM rate effects (IRATE: 1 on, as the thesis) and the projectile contact's penalty scale
$ (SFS = SFM: 10, the thesis's)
I IRATE   1
R PSCALE  10.0
$ the plate (full size, Lx x Ly x T) and the side of its SPH core in the full plate
C SIZE    500x500x50
I CORE    108
$ the early time-step curve (0: none), the end time (ms), a cycle limit (0: none)
I LCTM    10
R ENDT    0.25
I ENDCYC  0
*PARAMETER_EXPRESSION
R GFCX    0.006826758*GFSCALE
R GFTX    6.826758e-05*GFSCALE
R GFSX    6.826758e-05*GFSCALE
R VNEG    -VEL
R VMAX    2.2*VEL
R TIESST  -0.6*SPACING
$ the thesis: dt <= 1e-5 ms for the first 0.1 ms at 1 mm, a tenth of the particles' CFL
$ step; the same tenth at any spacing
R DTEARLY 1.0e-5*SPACING
R DTOUT   ENDT/250
*CONTROL_TERMINATION
$   ENDTIM    ENDCYC     DTMIN    ENDENG
     &ENDT   &ENDCYC       0.0       0.0
*CONTROL_TIMESTEP
$   DTINIT    TSSFAC      ISDO    TSLIMT     DT2MS      LCTM     ERODE     MS1ST
       0.0       0.9         0       0.0       0.0     &LCTM         0         0
*DEFINE_CURVE
$     LCID      SIDR       SFA       SFO
        10         0       1.0  &DTEARLY
$ the largest step (times SFO) against time: 1 until 0.1 ms, then no limit
                 0.0                 1.0
                 0.1                 1.0
           0.1000001               1.0e6
              1000.0               1.0e6
*CONTROL_SPH
$     NCBS     BOXID        DT      IDIM   NMNEIGH      FORM     START      MAXV
         1         0     1e+20         3       150         1       0.0     &VMAX
*CONTROL_BULK_VISCOSITY
$       Q1        Q2      TYPE
       1.5      0.06
*DATABASE_GLSTAT
    &DTOUT
*DATABASE_RBDOUT
    &DTOUT
$ the plate: hexahedra (part 1, ELFORM 1) and particles (part 2), both CSCM (material 1)
*SECTION_SOLID
$    SECID    ELFORM
         1         1
*SECTION_SPH
$    SECID      CSLH      HMIN      HMAX
         2       1.2       0.2       2.0
*HOURGLASS
$ the particles' artificial viscosity: quadratic Q1 1.5, linear Q2 1.0 (the thesis's)
$     HGID       IHQ        QM       IBQ        Q1        Q2
         2         0       0.0         0       1.5       1.0
*MAT_CSCM
$ crater material cscm --fpc 42 --dagg 8 (UNITS 0), the knobs above as parameters
         1      &RHO         1        0.    &IRATE        0.        0.         0
        0.
 12.819743 14.040671    &ALPHA    &THETA    &LAMDA     19.29        0.        0.
   0.74735 .78764576      0.17 56.032492      0.66 .94387632      0.16 57.032492
        5.       &XD      0.05      0.25     0.349
      100.     &GFCX       0.1     &GFTX     &GFSX        5.        1.        0.
6.753666-4      0.78.002712572      0.48 .02805629 .02805629        1.        1.
$ the projectile: a rigid O-grid hex sphere (part 3), moving along z only
*SECTION_SOLID
         3         1
*MAT_RIGID
$      MID        RO         E        PR
         3    7.8e-6     210.0       0.3
$      CMO      CON1      CON2
       1.0       4.0       7.0
*INITIAL_VELOCITY_GENERATION
$       ID      STYP     OMEGA        VX        VY        VZ
         3         2       0.0       0.0       0.0     &VNEG
       0.0       0.0       0.0       0.0       0.0       1.0
*CONTACT_TIED_NODES_TO_SURFACE_CONSTRAINED_OFFSET_ID
         1core to far field
$     SSID      MSID     SSTYP     MSTYP
         1         1         4         0

$      SFS       SFM       SST
       1.0       1.0   &TIESST
*CONTACT_AUTOMATIC_NODES_TO_SURFACE_ID
         2sphere on core
$     SSID      MSID     SSTYP     MSTYP
         2         3         3         3
$       FS        FD        DC        VC       VDC    PENCHK        BT        DT
       0.0       0.0       0.0       0.0       0.0         0       0.0     1e+20
$      SFS       SFM       SST       MST
   &PSCALE   &PSCALE       0.0       0.0
$     SOFT    SOFSCL    LCIDAB    MAXPAR     SBOPT     DEPTH     BSORT    FRCFRQ
         1       0.1         0     1.025         2         2         1         1
*INCLUDE
plate_size=&SIZE_core=&CORE_dx=&SPACING_rho=&RHO_sphhg=2.k
*INCLUDE
projectile_spc=no_rho=7.8e-6.k
*END
