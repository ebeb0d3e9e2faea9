<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SphBlast" guid="{b39b43bc-2873-8e2c-16d5-de83a29f535d}" description="Godunov-type SPH (Sirotkin &amp; Yoh 2013) blast-wave and shock-tube solver, planar, cylindrical or spherical: charge_energy in, probe pressure histories out" author="sphblast contributors" version="0.1.0" license="MIT OR Apache-2.0" generationTool="sphblast 0.1.0 (src/fmi/model_description.rs)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SphBlast" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="Pa.s"><BaseUnit kg="1" m="-1" s="-1"/></Unit>
    <Unit name="J/m2"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="J/m3"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Scene" description="Initial-value problem to run">
      <Enumeration>
        <Item name="sod" value="1" description="Sod shock tube (Toro test 1): (1, 0, 1) | (0.125, 0, 0.1), x0 = 0.5, t_end = 0.25; exact Riemann reference"/>
        <Item name="sjogreen" value="2" description="Sjogreen / 123 double rarefaction (Toro test 2): (1, -2, 0.4) | (1, 2, 0.4), x0 = 0.5, t_end = 0.15; exact"/>
        <Item name="blast_left" value="3" description="blast, left half of Woodward-Colella (Toro test 3): (1, 0, 1000) | (1, 0, 0.01), x0 = 0.5, t_end = 0.012; exact"/>
        <Item name="blast_right" value="4" description="blast, right half of Woodward-Colella (Toro test 4): (1, 0, 0.01) | (1, 0, 100), x0 = 0.5, t_end = 0.035; exact"/>
        <Item name="collision" value="5" description="collision of two strong shocks (Toro test 5): (5.99924, 19.5975, 460.894) | (5.99242, -6.19633, 46.0950), x0 = 0.5, t_end = 0.035; exact"/>
        <Item name="woodward_colella" value="6" description="Woodward-Colella interacting blasts: rho = 1, p = 1000 | 0.01 | 100 on [0,0.1] [0.1,0.9] [0.9,1], walls at 0 and 1, t_end = 0.038; fine-grid MUSCL-Hancock reference"/>
        <Item name="riemann" value="7" description="any Riemann problem: left/right (rho, u, p), gamma, x0 (default 0.5), t_end (default 0.2); exact (planar; --geometry cylindrical|spherical: both states at rest, the jump at r = x0, a radial fine-grid reference)"/>
        <Item name="charge" value="8" description="planar charge: wall at x = 0, charge gas on [0, width] heated by charge_energy, ambient gas to the wall at tube length; planar Sedov law"/>
        <Item name="leblanc" value="9" description="Leblanc shock tube, gamma = 5/3: (rho, u, eps) = (1, 0, 0.1) | (0.001, 0, 1e-7), i.e. p = 0.0667 | 6.67e-11; [0, 9], x0 = 3, t = 6 scaled to [0, 1], x0 = 1/3, t_end = 2/3; equal particle spacing (masses 1000:1); exact"/>
        <Item name="vacuum" value="10" description="double rarefaction opening a vacuum: (1, -4, 0.4) | (1, 4, 0.4), x0 = 0.5, t_end = 0.1; exact (vacuum between x0 -/+ 0.26 t)"/>
        <Item name="noh" value="11" description="Noh, gamma = 5/3: rho = 1, u = -1, p = 1e-6 into a wall at x = 0 (planar; --geometry cylindrical|spherical: into the axis or centre), t_end = 0.6; analytic: shock at x = t/3, behind it rho = 4, 16 or 64, u = 0, p = 4/3, 16/3 or 64/3, eps = 1/2"/>
        <Item name="blast_1e10" value="12" description="planar blast, pressure ratio 1e10: (1, 0, 1e4) | (1, 0, 1e-6), x0 = 0.5, t_end = 0.0038; exact"/>
        <Item name="mach100" value="13" description="single Mach-100 shock into (1, 0, 1): left state from Rankine-Hugoniot (rho 5.9970, u 98.591, p 11666.5 at gamma = 1.4), x0 = 0.2, t_end = 0.005; exact (one shock)"/>
        <Item name="sedov" value="14" description="Sedov point blast (planar/cylindrical/spherical): charge_energy (default 1) in the 4 innermost shells of a cold gas rho0 = 1, p0 = 1e-6 E/R^j, t_end = 1 (shock at R ~ 1), N shells across R, wall at 1.25 R; exact Sedov reference"/>
        <Item name="free_air" value="15" description="charge in free air (planar/cylindrical/spherical): tnt (JWL, 1 kg) or balloon at r = 0 in air (1.225 kg/m3, 101325 Pa), N shells across the charge radius, then growing; probes 1, 2, 5, 10 m; t_end = KB t_a + 2 t_o at the farthest probe"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="RiemannSolver" description="Riemann solver of the pair interaction">
      <Enumeration>
        <Item name="llf" value="1" description="Local Lax-Friedrichs in Lagrangian form (Sirotkin &amp; Yoh 2013, Sec. 2.2)"/>
        <Item name="hll" value="2" description="HLL with Roe-averaged Lagrangian speeds (Sirotkin &amp; Yoh 2013, Eqs. 32-35)"/>
        <Item name="exact" value="3" description="exact ideal-gas Riemann solver (Toro 2009, Ch. 4)"/>
        <Item name="hllc" value="4" description="HLLC in mass coordinates: contact-keeping, with HLL&apos;s Lagrangian wave speeds and a 10 % HLL share at strong pressure jumps"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Mode" description="Scheme: corrected (the face form, frame independent, orders 1 and 2) or the paper&apos;s pair form (order 1)">
      <Enumeration>
        <Item name="corrected" value="1" description="the face form: one Riemann problem per face between neighbouring particles, each particle changed by the difference of its two faces (frame independent; orders 1 and 2, every solver)"/>
        <Item name="paper" value="2" description="the pair form of Sirotkin &amp; Yoh (2013): every kernel pair, weight k_ij = 2 W&apos;_ij (order 1; llf, hll, exact)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Geometry" description="Symmetry of the problem: planar slabs, cylindrical rings or spherical shells">
      <Enumeration>
        <Item name="default" value="0" description="the scene&apos;s own, as on the command line: spherical for sedov and free_air, planar for noh, riemann and every other scene (the start value)"/>
        <Item name="planar" value="1" description="plane symmetry (x &gt;= 0 next to a wall or the centre plane); energies J/m2, masses kg/m2"/>
        <Item name="cylindrical" value="2" description="line symmetry, r = distance from the axis; energies J/m, masses kg/m"/>
        <Item name="spherical" value="3" description="point symmetry, r = distance from the centre; energies J, masses kg"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ChargeModel" description="Charge of the free_air scene">
      <Enumeration>
        <Item name="balloon" value="1" description="ideal-gas sphere/cylinder/slab of radius charge.radius at ambient density holding charge_energy"/>
        <Item name="tnt" value="2" description="TNT products (JWL, LLNL set) at 1630 kg/m3 with E0 = 7 GJ/m3, radius from charge.mass"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Limiter" description="Slope limiter of the second-order reconstruction (order = 2)">
      <Enumeration>
        <Item name="minmod" value="1" description="minmod: the smaller one-sided slope (the most dissipative)"/>
        <Item name="van_leer" value="2" description="van Leer: harmonic mean of the one-sided slopes"/>
        <Item name="mc" value="3" description="monotonised central: min(2|s1|, 2|s2|, |s1 + s2|/2) (the least dissipative)"/>
        <Item name="hybrid" value="4" description="per wave: MC on the sound waves (van Leer inside compressive shocks), superbee on the contact wave (the default)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Instantiation, initialisation, scene and solver set-up"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusDiscard" description="Steps that failed and were discarded"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
    <Category name="logStep" description="One line per fmi2DoStep: substeps and step sizes"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.00035" stepSize="5e-6"/>
  <VendorAnnotations>
    <Tool name="sphblast">
      <Bounds>
        <ExclusiveMin name="cfl" value="0.0"/>
        <ExclusiveMin name="gamma" value="1.0"/>
        <ExclusiveMin name="left.density" value="0.0"/>
        <ExclusiveMin name="right.density" value="0.0"/>
        <ExclusiveMin name="charge.width" value="0.0"/>
        <ExclusiveMin name="ambient.density" value="0.0"/>
        <ExclusiveMin name="ambient.pressure" value="0.0"/>
        <ExclusiveMin name="tube.length" value="0.0"/>
        <ExclusiveMin name="charge.mass" value="0.0"/>
        <Gap name="particles" first="0" last="1"/>
      </Bounds>
    </Tool>
  </VendorAnnotations>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="scene" valueReference="0" description="Scene (initial-value problem); the Toro shock tubes are dimensionless, charge is in SI units" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Scene" start="8"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="riemann_solver" valueReference="1" description="Riemann solver of the pair interaction" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="RiemannSolver" start="4"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="mode" valueReference="2" description="Scheme: corrected (the face form, the default) or paper (the paper&apos;s pair form, order 1)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Mode" start="1"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="particles" valueReference="3" description="Resolution, as on the command line: particles per unit length (per metre for charge; shock tubes: on the left side with equal masses, on the denser side in the geometric layout of sod and riemann, on both sides in leblanc&apos;s equal spacing); sedov: shells across the shock radius; free_air: shells across the charge radius (20-40 typical, the cost grows like N^2); -1 (the start value) = the scene&apos;s own default, as on the command line: 400, and 20 for free_air; 0 and 1 are refused" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="10000000" start="-1"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="threads" valueReference="4" description="Worker threads of this instance&apos;s own pool (joined in fmi2FreeInstance; at most the machine&apos;s logical CPUs share the pair loop, from 512 particles on, where the measured step times say it pays); outputs are bitwise identical for any value" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="256" start="1"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="cfl" valueReference="5" description="Acoustic Courant number, 0 &lt; cfl &lt;= 1" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="gamma" valueReference="6" description="Ratio of specific heats of every gas, 1 &lt; gamma &lt;= 10" causality="parameter" variability="fixed" initial="exact">
      <Real min="1.0" max="10.0" start="1.4"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="geometry" valueReference="7" description="Symmetry of sedov, free_air, noh and riemann (x is then the radius r from the centre plane, axis or point; radial riemann: both states at rest, the jump at r = diaphragm_position); default (the start value) = the scene&apos;s own, as on the command line: spherical for sedov and free_air, planar for noh, riemann and the other scenes; those others take planar only" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Geometry" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="order" valueReference="8" description="Order of accuracy: 1 (piecewise-constant states at the faces) or 2 (the default: limited linear reconstruction, slopes limited per characteristic and traced to the half step); both frame independent in mode corrected; mode paper needs order = 1" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="2"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="limiter" valueReference="9" description="Slope limiter of order 2" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Limiter" start="4"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="left.density" valueReference="10" description="riemann scene: left density (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="left.velocity" valueReference="11" description="riemann scene: left velocity" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="left.pressure" valueReference="12" description="riemann scene: left pressure (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="right.density" valueReference="13" description="riemann scene: right density (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.125"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="right.velocity" valueReference="14" description="riemann scene: right velocity" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="right.pressure" valueReference="15" description="riemann scene: right pressure (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="diaphragm_position" valueReference="16" description="riemann scene: initial discontinuity position x0" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="charge.width" valueReference="20" description="charge scene: width of the charge next to the reflecting wall at x = 0 (&gt; 0, &lt; tube.length, &gt;= 2 particle spacings)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="ambient.density" valueReference="21" description="charge scene: ambient (and charge) gas density; free_air: air density (&gt; 0). Not used by sedov (rho0 = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.0" start="1.225"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="ambient.pressure" valueReference="22" description="charge and free_air scenes: ambient pressure (&gt; 0). Not used by sedov (p0 = 1e-6 E/R^j)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0.0" start="101325.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="tube.length" valueReference="23" description="charge scene: tube length; a reflecting wall closes the tube there (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="2.5"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="charge.model" valueReference="24" description="free_air scene: tnt (JWL products at 1630 kg/m3 with E0 = 7 GJ/m3, energy from charge.mass; the charge_energy input is ignored) or balloon (ideal gas at ambient density, radius charge.radius, energy from the charge_energy input)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ChargeModel" start="2"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="charge.mass" valueReference="25" description="free_air scene: charge mass in kg (spherical), kg/m (cylindrical), kg/m2 (planar), &gt; 0; tnt: sets the charge radius (m = 4/3 pi r^3 1630 kg/m3, pi r^2 1630, r 1630) and energy; balloon: sets the automatic charge.radius. Automatic probes scale with its cube root" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="charge.radius" valueReference="26" description="free_air balloon: charge radius (&gt; 0); -1 = automatic: the radius of a TNT charge of charge.mass (0.0527 m for 1 kg spherical). Ignored by tnt (its radius follows from charge.mass)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="wall.standoff" valueReference="27" description="free_air scene: a rigid wall (plane, cylinder or sphere) at this distance R from the charge centre, the shells ending on it; 0 = no wall (the only value the other scenes allow). R must lie beyond 2 charge radii and beyond every probe (automatic probes then lie within R). The wall_velocity input moves it; its load is in the wall_* outputs" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="charge.afterburn_energy" valueReference="28" description="free_air tnt: energy per m3 of the unreacted charge released into the products at a constant rate from charge.afterburn_start to charge.afterburn_end, a stand-in for their afterburning in air (the commercial codes&apos; linear JWL afterburn option; E0 = 7e9 J/m3). 0 = none (the only value the other scenes and balloon allow)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/m3" min="0.0" max="21000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="charge.afterburn_start" valueReference="29" description="free_air tnt with charge.afterburn_energy &gt; 0: start of the afterburn release (&gt;= 0; time since the detonation)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="charge.afterburn_end" valueReference="30" description="free_air tnt with charge.afterburn_energy &gt; 0: end of the afterburn release (&gt; charge.afterburn_start)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="charge.programmed_burn" valueReference="50" description="free_air tnt: 1 = detonate the charge from its centre (a programmed burn: each shell lit at r/D with TNT&apos;s D = 6930 m/s, the front spread over 1.5 shells, or burnt by compression to the CJ volume; the energy is the same), 0 = release the products at rest at once (a constant-volume detonation), -1 = automatic: 1 for tnt (the default), none for balloon and the other scenes, which allow -1 or 0" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="1" start="-1"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="max_steps" valueReference="51" description="Step budget of the run, as the command line&apos;s --max-steps: a fmi2DoStep whose substeps, added to those of the steps before it, would exceed it (projected from the current substep, checked every 100 substeps) stops and returns fmi2Discard, the instance unchanged, instead of computing for hours (a tiny hot charge takes tiny steps); the log names the projected count. Raise it for very long or very fine runs" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="100000000"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="probe[1].position" valueReference="31" description="Position of probe 1; -1 = automatic: a + (1 - 0.5)(b - a)/8 over the scene&apos;s window (a, b) (for charge (a, b) = (charge.width, tube.length)); an explicit position must lie in the window (in [0, tube.length] for charge; radial noh: the radius r in [0, 1.2 x the shock radius at the stop time]; radial riemann: r in [0, diaphragm_position + 0.5], clipped to the modelled shells). sedov and free_air: the radius r; automatic = 1/8 of the farthest explicit probe radius, or without one of the scene&apos;s farthest default probe (free_air: 10 m x (W/1 kg)^(1/3), W the TNT mass or charge_energy/4.184 MJ, or 0.75 x wall.standoff with a wall; sedov: 0.9 x the exact shock radius at the stop time); free_air: explicit radii also size the modelled range; sedov: they must lie inside its outer wall at 1.25 x the exact shock radius at the stop time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="probe[2].position" valueReference="32" description="Position of probe 2; -1 = automatic: a + (2 - 0.5)(b - a)/8 over the scene&apos;s window (a, b) (for charge (a, b) = (charge.width, tube.length)); an explicit position must lie in the window (in [0, tube.length] for charge; radial noh: the radius r in [0, 1.2 x the shock radius at the stop time]; radial riemann: r in [0, diaphragm_position + 0.5], clipped to the modelled shells). sedov and free_air: the radius r; automatic = 2/8 of the farthest explicit probe radius, or without one of the scene&apos;s farthest default probe (free_air: 10 m x (W/1 kg)^(1/3), W the TNT mass or charge_energy/4.184 MJ, or 0.75 x wall.standoff with a wall; sedov: 0.9 x the exact shock radius at the stop time); free_air: explicit radii also size the modelled range; sedov: they must lie inside its outer wall at 1.25 x the exact shock radius at the stop time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="probe[3].position" valueReference="33" description="Position of probe 3; -1 = automatic: a + (3 - 0.5)(b - a)/8 over the scene&apos;s window (a, b) (for charge (a, b) = (charge.width, tube.length)); an explicit position must lie in the window (in [0, tube.length] for charge; radial noh: the radius r in [0, 1.2 x the shock radius at the stop time]; radial riemann: r in [0, diaphragm_position + 0.5], clipped to the modelled shells). sedov and free_air: the radius r; automatic = 3/8 of the farthest explicit probe radius, or without one of the scene&apos;s farthest default probe (free_air: 10 m x (W/1 kg)^(1/3), W the TNT mass or charge_energy/4.184 MJ, or 0.75 x wall.standoff with a wall; sedov: 0.9 x the exact shock radius at the stop time); free_air: explicit radii also size the modelled range; sedov: they must lie inside its outer wall at 1.25 x the exact shock radius at the stop time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="probe[4].position" valueReference="34" description="Position of probe 4; -1 = automatic: a + (4 - 0.5)(b - a)/8 over the scene&apos;s window (a, b) (for charge (a, b) = (charge.width, tube.length)); an explicit position must lie in the window (in [0, tube.length] for charge; radial noh: the radius r in [0, 1.2 x the shock radius at the stop time]; radial riemann: r in [0, diaphragm_position + 0.5], clipped to the modelled shells). sedov and free_air: the radius r; automatic = 4/8 of the farthest explicit probe radius, or without one of the scene&apos;s farthest default probe (free_air: 10 m x (W/1 kg)^(1/3), W the TNT mass or charge_energy/4.184 MJ, or 0.75 x wall.standoff with a wall; sedov: 0.9 x the exact shock radius at the stop time); free_air: explicit radii also size the modelled range; sedov: they must lie inside its outer wall at 1.25 x the exact shock radius at the stop time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="probe[5].position" valueReference="35" description="Position of probe 5; -1 = automatic: a + (5 - 0.5)(b - a)/8 over the scene&apos;s window (a, b) (for charge (a, b) = (charge.width, tube.length)); an explicit position must lie in the window (in [0, tube.length] for charge; radial noh: the radius r in [0, 1.2 x the shock radius at the stop time]; radial riemann: r in [0, diaphragm_position + 0.5], clipped to the modelled shells). sedov and free_air: the radius r; automatic = 5/8 of the farthest explicit probe radius, or without one of the scene&apos;s farthest default probe (free_air: 10 m x (W/1 kg)^(1/3), W the TNT mass or charge_energy/4.184 MJ, or 0.75 x wall.standoff with a wall; sedov: 0.9 x the exact shock radius at the stop time); free_air: explicit radii also size the modelled range; sedov: they must lie inside its outer wall at 1.25 x the exact shock radius at the stop time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="probe[6].position" valueReference="36" description="Position of probe 6; -1 = automatic: a + (6 - 0.5)(b - a)/8 over the scene&apos;s window (a, b) (for charge (a, b) = (charge.width, tube.length)); an explicit position must lie in the window (in [0, tube.length] for charge; radial noh: the radius r in [0, 1.2 x the shock radius at the stop time]; radial riemann: r in [0, diaphragm_position + 0.5], clipped to the modelled shells). sedov and free_air: the radius r; automatic = 6/8 of the farthest explicit probe radius, or without one of the scene&apos;s farthest default probe (free_air: 10 m x (W/1 kg)^(1/3), W the TNT mass or charge_energy/4.184 MJ, or 0.75 x wall.standoff with a wall; sedov: 0.9 x the exact shock radius at the stop time); free_air: explicit radii also size the modelled range; sedov: they must lie inside its outer wall at 1.25 x the exact shock radius at the stop time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="probe[7].position" valueReference="37" description="Position of probe 7; -1 = automatic: a + (7 - 0.5)(b - a)/8 over the scene&apos;s window (a, b) (for charge (a, b) = (charge.width, tube.length)); an explicit position must lie in the window (in [0, tube.length] for charge; radial noh: the radius r in [0, 1.2 x the shock radius at the stop time]; radial riemann: r in [0, diaphragm_position + 0.5], clipped to the modelled shells). sedov and free_air: the radius r; automatic = 7/8 of the farthest explicit probe radius, or without one of the scene&apos;s farthest default probe (free_air: 10 m x (W/1 kg)^(1/3), W the TNT mass or charge_energy/4.184 MJ, or 0.75 x wall.standoff with a wall; sedov: 0.9 x the exact shock radius at the stop time); free_air: explicit radii also size the modelled range; sedov: they must lie inside its outer wall at 1.25 x the exact shock radius at the stop time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="probe[8].position" valueReference="38" description="Position of probe 8; -1 = automatic: a + (8 - 0.5)(b - a)/8 over the scene&apos;s window (a, b) (for charge (a, b) = (charge.width, tube.length)); an explicit position must lie in the window (in [0, tube.length] for charge; radial noh: the radius r in [0, 1.2 x the shock radius at the stop time]; radial riemann: r in [0, diaphragm_position + 0.5], clipped to the modelled shells). sedov and free_air: the radius r; automatic = 8/8 of the farthest explicit probe radius, or without one of the scene&apos;s farthest default probe (free_air: 10 m x (W/1 kg)^(1/3), W the TNT mass or charge_energy/4.184 MJ, or 0.75 x wall.standoff with a wall; sedov: 0.9 x the exact shock radius at the stop time); free_air: explicit radii also size the modelled range; sedov: they must lie inside its outer wall at 1.25 x the exact shock radius at the stop time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="scene_id" valueReference="40" description="Integer twin of the Enumeration scene, for masters that ignore Enumeration variables (libcosim, ecos): 0 = use scene; else the item number (1=sod, 2=sjogreen, 3=blast_left, 4=blast_right, 5=collision, 6=woodward_colella, 7=riemann, 8=charge, 9=leblanc, 10=vacuum, 11=noh, 12=blast_1e10, 13=mach100, 14=sedov, 15=free_air), which is then used; with scene also set away from its start value (8) to a different item, an error (scene at its start value counts as not set)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="15" start="0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="riemann_solver_id" valueReference="41" description="Integer twin of the Enumeration riemann_solver, for masters that ignore Enumeration variables (libcosim, ecos): 0 = use riemann_solver; else the item number (1=llf, 2=hll, 3=exact, 4=hllc), which is then used; with riemann_solver also set away from its start value (4) to a different item, an error (riemann_solver at its start value counts as not set)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="mode_id" valueReference="42" description="Integer twin of the Enumeration mode, for masters that ignore Enumeration variables (libcosim, ecos): 0 = use mode; else the item number (1=corrected, 2=paper), which is then used; with mode also set away from its start value (1) to a different item, an error (mode at its start value counts as not set)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="geometry_id" valueReference="43" description="Integer twin of the Enumeration geometry, for masters that ignore Enumeration variables (libcosim, ecos): 0 = use geometry; else the item number (1=planar, 2=cylindrical, 3=spherical), which is then used; with geometry also set away from its start value (0) to a different item, an error (geometry at its start value counts as not set)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="charge_model_id" valueReference="44" description="Integer twin of the Enumeration charge.model, for masters that ignore Enumeration variables (libcosim, ecos): 0 = use charge.model; else the item number (1=balloon, 2=tnt), which is then used; with charge.model also set away from its start value (2) to a different item, an error (charge.model at its start value counts as not set)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="limiter_id" valueReference="45" description="Integer twin of the Enumeration limiter, for masters that ignore Enumeration variables (libcosim, ecos): 0 = use limiter; else the item number (1=minmod, 2=van_leer, 3=mc, 4=hybrid), which is then used; with limiter also set away from its start value (4) to a different item, an error (limiter at its start value counts as not set)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="charge_energy" valueReference="100" description="charge, sedov and free_air balloon: energy released by the charge so far, in J (spherical), J/m (cylindrical), J/m2 (planar, per unit cross-section in x &gt;= 0) (cumulative; a value below what the steps have released so far is an error, except a round-off jitter of at most 1e-12 relative, which is ignored; before a step it may be set again, lower too). Its value at the end of initialisation is deposited at the start time as internal energy of the charge gas (sedov: the 4 innermost shells; it also sizes the scene and its exact reference, so it must be &gt; 0 there; the command line&apos;s default E for sedov is 1, the start value is the charge scene&apos;s); a rise during a step is deposited uniformly over that step. Ignored by the other scenes and by free_air tnt (the energy comes from the JWL products; logged at initialisation)" causality="input" variability="continuous">
      <Real min="0.0" start="100000000.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="wall_velocity" valueReference="101" description="Velocity of the right wall (charge, woodward_colella, and free_air with wall.standoff &gt; 0), positive away from the charge (+x), applied over the next step; must stay 0 for every other scene (sedov&apos;s and free_air&apos;s outer walls without wall.standoff only bound the modelled range); at most 1e6 m/s away from the gas (faster, the vacuum it opens only costs steps; into the gas a wall far faster than its sound makes the step fail: fmi2Discard)" causality="input" variability="continuous">
      <Real unit="m/s" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="total_mass" valueReference="200" description="Total mass of the active particles: kg/m2 (planar), kg/m (cylindrical), kg (spherical)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="total_momentum" valueReference="201" description="Total momentum of the active particles: Pa.s (planar); in radial geometry the sum of m u along r (not a conserved quantity)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="total_energy" valueReference="202" description="Total (internal + kinetic) energy of the active particles: J/m2 (planar), J/m (cylindrical), J (spherical); for charge = initial gas energy + charge energy deposited so far + wall work" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="interface_position" valueReference="203" description="Position of the first material interface (charge: charge gas | ambient; tubes: the contact), -1 if none" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="particle_count" valueReference="204" description="Number of particles (active and buffer)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="step_count" valueReference="205" description="Solver substeps taken so far" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="clipped_pairs" valueReference="206" description="Pair interactions whose p* was clipped at 0 so far" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="wall_pressure" valueReference="207" description="Pressure on the right wall (charge, woodward_colella, free_air with wall.standoff &gt; 0): the face pressure p* of the Riemann problem between the particle next to the wall and its mirror that the last substep applied to the wall (the pressure wall_work uses; 0 across a vacuum gap), at the start the pressure of that particle; scenes with a free right end: the kernel-interpolated pressure at the last particle" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="wall_peak_pressure" valueReference="208" description="Largest wall_pressure so far (absolute, tracked at every substep); 0 for scenes with a free right end" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="wall_impulse" valueReference="209" description="Positive-phase impulse on the right wall: integral of (wall_pressure - p_ambient) dt over its first positive phase, as for the probes (p_ambient = ambient.pressure for charge and free_air); 0 for scenes with a free right end" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa.s"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="wall_arrival_time" valueReference="210" description="First time wall_pressure - p_ambient exceeds 0.1 % of p_ambient (interpolated within the substep), -1 before and for scenes with a free right end" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="wall_position" valueReference="211" description="Position of the right wall (x; the radius for free_air): its start (tube.length, wall.standoff) plus the integral of wall_velocity dt; 0 for scenes with a free right end" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="wall_work" valueReference="212" description="Work of the gas on the right wall per unit wall area, W = sum of p* u_w dt over the substeps (u_w = wall_velocity; 0 for a wall at rest); 0 for scenes with a free right end" causality="output" variability="continuous" initial="calculated">
      <Real unit="J/m2"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="wall_mean_pressure" valueReference="213" description="Mean of wall_pressure over the last communication step, (sum of p* dt over its substeps) / h: the pressure whose product with the step&apos;s wall_velocity is the step&apos;s wall_work; a master that extrapolates it (centred at the step&apos;s midpoint) couples at second order in h. Before the first step, wall_pressure; 0 for scenes with a free right end" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="probe[1].pressure" valueReference="1010" description="Kernel-interpolated pressure at probe 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="probe[1].density" valueReference="1011" description="Kernel-interpolated density at probe 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="probe[1].velocity" valueReference="1012" description="Kernel-interpolated velocity at probe 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="probe[1].peak_pressure" valueReference="1013" description="Largest pressure at probe 1 so far (tracked at every substep)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="probe[1].impulse" valueReference="1014" description="Positive-phase impulse at probe 1: integral of the overpressure (p - p_ambient) dt from the arrival time to the end of the first positive phase (the first later time p - p_ambient falls to &lt;= 0), up to now while that phase goes on, 0 before arrival (trapezoid over substeps, the crossings interpolated; p_ambient = ambient.pressure for charge, the lower initial pressure otherwise). It differs from the integral of max(p - p_ambient, 0) over the whole run only after the first positive phase has ended: later positive phases (reflections) are not counted" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa.s"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="probe[1].arrival_time" valueReference="1015" description="First time the overpressure at probe 1 exceeds 0.1 % of p_ambient (interpolated within the substep), -1 before" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="probe[1].positive_duration" valueReference="1016" description="Duration of the first positive phase at probe 1: from the arrival time to the first later time p - p_ambient falls to &lt;= 0 (interpolated within the substep); while that phase goes on, the time since arrival (it then grows with time; constant once the phase has ended); -1 before arrival" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="probe[1].peak_underpressure" valueReference="1017" description="Peak underpressure at probe 1: max(p_ambient - p) over the negative phase that follows the first positive phase (a magnitude, &gt;= 0), 0 before that phase starts" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="probe[1].negative_impulse" valueReference="1018" description="Negative-phase impulse at probe 1: integral of (p_ambient - p) dt from the end of the first positive phase to the first later time p rises back to &gt;= p_ambient (a magnitude, &gt;= 0; up to now while the negative phase goes on; trapezoid over substeps, the crossings interpolated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa.s"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="probe[1].negative_duration" valueReference="1019" description="Duration of the negative phase at probe 1 (from the end of the first positive phase until p rises back to &gt;= p_ambient); while it goes on, the time since its start; -1 before it starts" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="probe[2].pressure" valueReference="1020" description="Kernel-interpolated pressure at probe 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="probe[2].density" valueReference="1021" description="Kernel-interpolated density at probe 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="probe[2].velocity" valueReference="1022" description="Kernel-interpolated velocity at probe 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="probe[2].peak_pressure" valueReference="1023" description="Largest pressure at probe 2 so far (tracked at every substep)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="probe[2].impulse" valueReference="1024" description="Positive-phase impulse at probe 2: integral of the overpressure (p - p_ambient) dt from the arrival time to the end of the first positive phase (the first later time p - p_ambient falls to &lt;= 0), up to now while that phase goes on, 0 before arrival (trapezoid over substeps, the crossings interpolated; p_ambient = ambient.pressure for charge, the lower initial pressure otherwise). It differs from the integral of max(p - p_ambient, 0) over the whole run only after the first positive phase has ended: later positive phases (reflections) are not counted" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa.s"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="probe[2].arrival_time" valueReference="1025" description="First time the overpressure at probe 2 exceeds 0.1 % of p_ambient (interpolated within the substep), -1 before" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="probe[2].positive_duration" valueReference="1026" description="Duration of the first positive phase at probe 2: from the arrival time to the first later time p - p_ambient falls to &lt;= 0 (interpolated within the substep); while that phase goes on, the time since arrival (it then grows with time; constant once the phase has ended); -1 before arrival" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="probe[2].peak_underpressure" valueReference="1027" description="Peak underpressure at probe 2: max(p_ambient - p) over the negative phase that follows the first positive phase (a magnitude, &gt;= 0), 0 before that phase starts" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="probe[2].negative_impulse" valueReference="1028" description="Negative-phase impulse at probe 2: integral of (p_ambient - p) dt from the end of the first positive phase to the first later time p rises back to &gt;= p_ambient (a magnitude, &gt;= 0; up to now while the negative phase goes on; trapezoid over substeps, the crossings interpolated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa.s"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="probe[2].negative_duration" valueReference="1029" description="Duration of the negative phase at probe 2 (from the end of the first positive phase until p rises back to &gt;= p_ambient); while it goes on, the time since its start; -1 before it starts" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="probe[3].pressure" valueReference="1030" description="Kernel-interpolated pressure at probe 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="probe[3].density" valueReference="1031" description="Kernel-interpolated density at probe 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="probe[3].velocity" valueReference="1032" description="Kernel-interpolated velocity at probe 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="probe[3].peak_pressure" valueReference="1033" description="Largest pressure at probe 3 so far (tracked at every substep)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="probe[3].impulse" valueReference="1034" description="Positive-phase impulse at probe 3: integral of the overpressure (p - p_ambient) dt from the arrival time to the end of the first positive phase (the first later time p - p_ambient falls to &lt;= 0), up to now while that phase goes on, 0 before arrival (trapezoid over substeps, the crossings interpolated; p_ambient = ambient.pressure for charge, the lower initial pressure otherwise). It differs from the integral of max(p - p_ambient, 0) over the whole run only after the first positive phase has ended: later positive phases (reflections) are not counted" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa.s"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="probe[3].arrival_time" valueReference="1035" description="First time the overpressure at probe 3 exceeds 0.1 % of p_ambient (interpolated within the substep), -1 before" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="probe[3].positive_duration" valueReference="1036" description="Duration of the first positive phase at probe 3: from the arrival time to the first later time p - p_ambient falls to &lt;= 0 (interpolated within the substep); while that phase goes on, the time since arrival (it then grows with time; constant once the phase has ended); -1 before arrival" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="probe[3].peak_underpressure" valueReference="1037" description="Peak underpressure at probe 3: max(p_ambient - p) over the negative phase that follows the first positive phase (a magnitude, &gt;= 0), 0 before that phase starts" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="probe[3].negative_impulse" valueReference="1038" description="Negative-phase impulse at probe 3: integral of (p_ambient - p) dt from the end of the first positive phase to the first later time p rises back to &gt;= p_ambient (a magnitude, &gt;= 0; up to now while the negative phase goes on; trapezoid over substeps, the crossings interpolated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa.s"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="probe[3].negative_duration" valueReference="1039" description="Duration of the negative phase at probe 3 (from the end of the first positive phase until p rises back to &gt;= p_ambient); while it goes on, the time since its start; -1 before it starts" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="probe[4].pressure" valueReference="1040" description="Kernel-interpolated pressure at probe 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="probe[4].density" valueReference="1041" description="Kernel-interpolated density at probe 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="probe[4].velocity" valueReference="1042" description="Kernel-interpolated velocity at probe 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="probe[4].peak_pressure" valueReference="1043" description="Largest pressure at probe 4 so far (tracked at every substep)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="probe[4].impulse" valueReference="1044" description="Positive-phase impulse at probe 4: integral of the overpressure (p - p_ambient) dt from the arrival time to the end of the first positive phase (the first later time p - p_ambient falls to &lt;= 0), up to now while that phase goes on, 0 before arrival (trapezoid over substeps, the crossings interpolated; p_ambient = ambient.pressure for charge, the lower initial pressure otherwise). It differs from the integral of max(p - p_ambient, 0) over the whole run only after the first positive phase has ended: later positive phases (reflections) are not counted" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa.s"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="probe[4].arrival_time" valueReference="1045" description="First time the overpressure at probe 4 exceeds 0.1 % of p_ambient (interpolated within the substep), -1 before" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="probe[4].positive_duration" valueReference="1046" description="Duration of the first positive phase at probe 4: from the arrival time to the first later time p - p_ambient falls to &lt;= 0 (interpolated within the substep); while that phase goes on, the time since arrival (it then grows with time; constant once the phase has ended); -1 before arrival" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="probe[4].peak_underpressure" valueReference="1047" description="Peak underpressure at probe 4: max(p_ambient - p) over the negative phase that follows the first positive phase (a magnitude, &gt;= 0), 0 before that phase starts" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="probe[4].negative_impulse" valueReference="1048" description="Negative-phase impulse at probe 4: integral of (p_ambient - p) dt from the end of the first positive phase to the first later time p rises back to &gt;= p_ambient (a magnitude, &gt;= 0; up to now while the negative phase goes on; trapezoid over substeps, the crossings interpolated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa.s"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="probe[4].negative_duration" valueReference="1049" description="Duration of the negative phase at probe 4 (from the end of the first positive phase until p rises back to &gt;= p_ambient); while it goes on, the time since its start; -1 before it starts" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="probe[5].pressure" valueReference="1050" description="Kernel-interpolated pressure at probe 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="probe[5].density" valueReference="1051" description="Kernel-interpolated density at probe 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="probe[5].velocity" valueReference="1052" description="Kernel-interpolated velocity at probe 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="probe[5].peak_pressure" valueReference="1053" description="Largest pressure at probe 5 so far (tracked at every substep)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="probe[5].impulse" valueReference="1054" description="Positive-phase impulse at probe 5: integral of the overpressure (p - p_ambient) dt from the arrival time to the end of the first positive phase (the first later time p - p_ambient falls to &lt;= 0), up to now while that phase goes on, 0 before arrival (trapezoid over substeps, the crossings interpolated; p_ambient = ambient.pressure for charge, the lower initial pressure otherwise). It differs from the integral of max(p - p_ambient, 0) over the whole run only after the first positive phase has ended: later positive phases (reflections) are not counted" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa.s"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="probe[5].arrival_time" valueReference="1055" description="First time the overpressure at probe 5 exceeds 0.1 % of p_ambient (interpolated within the substep), -1 before" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="probe[5].positive_duration" valueReference="1056" description="Duration of the first positive phase at probe 5: from the arrival time to the first later time p - p_ambient falls to &lt;= 0 (interpolated within the substep); while that phase goes on, the time since arrival (it then grows with time; constant once the phase has ended); -1 before arrival" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="probe[5].peak_underpressure" valueReference="1057" description="Peak underpressure at probe 5: max(p_ambient - p) over the negative phase that follows the first positive phase (a magnitude, &gt;= 0), 0 before that phase starts" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="probe[5].negative_impulse" valueReference="1058" description="Negative-phase impulse at probe 5: integral of (p_ambient - p) dt from the end of the first positive phase to the first later time p rises back to &gt;= p_ambient (a magnitude, &gt;= 0; up to now while the negative phase goes on; trapezoid over substeps, the crossings interpolated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa.s"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="probe[5].negative_duration" valueReference="1059" description="Duration of the negative phase at probe 5 (from the end of the first positive phase until p rises back to &gt;= p_ambient); while it goes on, the time since its start; -1 before it starts" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="probe[6].pressure" valueReference="1060" description="Kernel-interpolated pressure at probe 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="probe[6].density" valueReference="1061" description="Kernel-interpolated density at probe 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="probe[6].velocity" valueReference="1062" description="Kernel-interpolated velocity at probe 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="probe[6].peak_pressure" valueReference="1063" description="Largest pressure at probe 6 so far (tracked at every substep)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="probe[6].impulse" valueReference="1064" description="Positive-phase impulse at probe 6: integral of the overpressure (p - p_ambient) dt from the arrival time to the end of the first positive phase (the first later time p - p_ambient falls to &lt;= 0), up to now while that phase goes on, 0 before arrival (trapezoid over substeps, the crossings interpolated; p_ambient = ambient.pressure for charge, the lower initial pressure otherwise). It differs from the integral of max(p - p_ambient, 0) over the whole run only after the first positive phase has ended: later positive phases (reflections) are not counted" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa.s"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="probe[6].arrival_time" valueReference="1065" description="First time the overpressure at probe 6 exceeds 0.1 % of p_ambient (interpolated within the substep), -1 before" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="probe[6].positive_duration" valueReference="1066" description="Duration of the first positive phase at probe 6: from the arrival time to the first later time p - p_ambient falls to &lt;= 0 (interpolated within the substep); while that phase goes on, the time since arrival (it then grows with time; constant once the phase has ended); -1 before arrival" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="probe[6].peak_underpressure" valueReference="1067" description="Peak underpressure at probe 6: max(p_ambient - p) over the negative phase that follows the first positive phase (a magnitude, &gt;= 0), 0 before that phase starts" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="probe[6].negative_impulse" valueReference="1068" description="Negative-phase impulse at probe 6: integral of (p_ambient - p) dt from the end of the first positive phase to the first later time p rises back to &gt;= p_ambient (a magnitude, &gt;= 0; up to now while the negative phase goes on; trapezoid over substeps, the crossings interpolated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa.s"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="probe[6].negative_duration" valueReference="1069" description="Duration of the negative phase at probe 6 (from the end of the first positive phase until p rises back to &gt;= p_ambient); while it goes on, the time since its start; -1 before it starts" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="probe[7].pressure" valueReference="1070" description="Kernel-interpolated pressure at probe 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="probe[7].density" valueReference="1071" description="Kernel-interpolated density at probe 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="probe[7].velocity" valueReference="1072" description="Kernel-interpolated velocity at probe 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="probe[7].peak_pressure" valueReference="1073" description="Largest pressure at probe 7 so far (tracked at every substep)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="probe[7].impulse" valueReference="1074" description="Positive-phase impulse at probe 7: integral of the overpressure (p - p_ambient) dt from the arrival time to the end of the first positive phase (the first later time p - p_ambient falls to &lt;= 0), up to now while that phase goes on, 0 before arrival (trapezoid over substeps, the crossings interpolated; p_ambient = ambient.pressure for charge, the lower initial pressure otherwise). It differs from the integral of max(p - p_ambient, 0) over the whole run only after the first positive phase has ended: later positive phases (reflections) are not counted" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa.s"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="probe[7].arrival_time" valueReference="1075" description="First time the overpressure at probe 7 exceeds 0.1 % of p_ambient (interpolated within the substep), -1 before" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="probe[7].positive_duration" valueReference="1076" description="Duration of the first positive phase at probe 7: from the arrival time to the first later time p - p_ambient falls to &lt;= 0 (interpolated within the substep); while that phase goes on, the time since arrival (it then grows with time; constant once the phase has ended); -1 before arrival" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="probe[7].peak_underpressure" valueReference="1077" description="Peak underpressure at probe 7: max(p_ambient - p) over the negative phase that follows the first positive phase (a magnitude, &gt;= 0), 0 before that phase starts" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="probe[7].negative_impulse" valueReference="1078" description="Negative-phase impulse at probe 7: integral of (p_ambient - p) dt from the end of the first positive phase to the first later time p rises back to &gt;= p_ambient (a magnitude, &gt;= 0; up to now while the negative phase goes on; trapezoid over substeps, the crossings interpolated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa.s"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="probe[7].negative_duration" valueReference="1079" description="Duration of the negative phase at probe 7 (from the end of the first positive phase until p rises back to &gt;= p_ambient); while it goes on, the time since its start; -1 before it starts" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="probe[8].pressure" valueReference="1080" description="Kernel-interpolated pressure at probe 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="probe[8].density" valueReference="1081" description="Kernel-interpolated density at probe 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/m3"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="probe[8].velocity" valueReference="1082" description="Kernel-interpolated velocity at probe 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="probe[8].peak_pressure" valueReference="1083" description="Largest pressure at probe 8 so far (tracked at every substep)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="probe[8].impulse" valueReference="1084" description="Positive-phase impulse at probe 8: integral of the overpressure (p - p_ambient) dt from the arrival time to the end of the first positive phase (the first later time p - p_ambient falls to &lt;= 0), up to now while that phase goes on, 0 before arrival (trapezoid over substeps, the crossings interpolated; p_ambient = ambient.pressure for charge, the lower initial pressure otherwise). It differs from the integral of max(p - p_ambient, 0) over the whole run only after the first positive phase has ended: later positive phases (reflections) are not counted" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa.s"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="probe[8].arrival_time" valueReference="1085" description="First time the overpressure at probe 8 exceeds 0.1 % of p_ambient (interpolated within the substep), -1 before" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="probe[8].positive_duration" valueReference="1086" description="Duration of the first positive phase at probe 8: from the arrival time to the first later time p - p_ambient falls to &lt;= 0 (interpolated within the substep); while that phase goes on, the time since arrival (it then grows with time; constant once the phase has ended); -1 before arrival" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="probe[8].peak_underpressure" valueReference="1087" description="Peak underpressure at probe 8: max(p_ambient - p) over the negative phase that follows the first positive phase (a magnitude, &gt;= 0), 0 before that phase starts" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="probe[8].negative_impulse" valueReference="1088" description="Negative-phase impulse at probe 8: integral of (p_ambient - p) dt from the end of the first positive phase to the first later time p rises back to &gt;= p_ambient (a magnitude, &gt;= 0; up to now while the negative phase goes on; trapezoid over substeps, the crossings interpolated)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa.s"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="probe[8].negative_duration" valueReference="1089" description="Duration of the negative phase at probe 8 (from the end of the first positive phase until p rises back to &gt;= p_ambient); while it goes on, the time since its start; -1 before it starts" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
