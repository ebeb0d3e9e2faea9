<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Sdof" guid="{4bf4c6c0-7b2b-bf14-0e88-56161f91f7cf}" description="Single-degree-of-freedom elastic-perfectly-plastic structure (UFC 3-340-02 / Biggs), integrated exactly for a pressure held constant over each step: pressure in, displacement and velocity out" author="sphblast contributors" version="0.1.0" license="MIT OR Apache-2.0" generationTool="sdof 0.1.0 (sdof/src/model_description.rs)" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Sdof" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Instantiation, initialisation, yield and unloading events"/>
    <Category name="logStatusWarning" description="Warnings, e.g. unknown categories given to fmi2SetDebugLogging (always logged)"/>
    <Category name="logStatusDiscard" description="Steps that failed and were discarded (always logged)"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.2" stepSize="0.0001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="mass" valueReference="0" description="Mass M (1e-6 to 1e12 kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-6" max="1e12" start="100.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="stiffness" valueReference="1" description="Elastic stiffness K (1e-3 to 1e15 N/m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.001" max="1e15" start="1000000.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="damping" valueReference="2" description="Viscous damping coefficient (0 to 1e15 N.s/m); the total is C = damping + 2 damping_ratio sqrt(K M)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0" max="1e15" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="damping_ratio" valueReference="3" description="Damping ratio zeta (0 to 100) added to damping as 2 zeta sqrt(K M)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="100" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="yield_resistance" valueReference="4" description="Yield resistance R_u of the elastic-perfectly-plastic resistance (1e-6 to 1e30 N; a huge value gives an elastic structure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="1e-6" max="1e30" start="50000.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="area" valueReference="5" description="Loaded area A (1e-6 to 1e6 m2): force = area (pressure - ambient_pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="1e-6" max="1e6" start="1.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="ambient_pressure" valueReference="6" description="Subtracted from the input pressure: 0 for an overpressure input, the ambient pressure (e.g. 101325) for an absolute one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="initial_displacement" valueReference="7" description="Displacement at the start time, elastic: |x0| &lt;= yield_resistance / stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="initial_velocity" valueReference="8" description="Velocity at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="pressure" valueReference="100" description="Pressure on the loaded face (finite), held constant over each fmi2DoStep; positive pushes towards positive displacement (away from the blast)" causality="input" variability="continuous">
      <Real unit="Pa" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="displacement" valueReference="200" description="Displacement x, positive away from the blast" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="velocity" valueReference="201" description="Velocity dx/dt, positive away from the blast (the blast FMU's wall_velocity)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="resistance" valueReference="202" description="Resistance R = K (x - plastic_displacement), |R| &lt;= R_u" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="max_displacement" valueReference="203" description="max |x| since the start time, turning points inside steps included" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="ductility" valueReference="204" description="max_displacement / (R_u / K)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="plastic_displacement" valueReference="205" description="Plastic offset (permanent set) x_p" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="kinetic_energy" valueReference="206" description="M v^2 / 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="strain_energy" valueReference="207" description="Recoverable elastic energy R^2 / (2 K)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="dissipated_energy" valueReference="208" description="Plastic work R_u int |dx_p| plus damping work int C v^2 dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="external_work" valueReference="209" description="int F v dt with F = area (pressure - ambient_pressure); equals kinetic + strain + dissipated minus the initial energy" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
