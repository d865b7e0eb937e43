<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="OdinGuidance" guid="{9681cb53-c429-55ac-347a-12894fff7cbd}" description="Guidance block for the ODIN AUV: the desired trajectory of J. Mar. Sci. Eng. 2023 Section 4.1 (6), for a RegionTrackingController with reference = 2" author="odin-fmu" version="0.1.0" copyright="Copyright (c) 2026 the odin-fmu authors" license="MIT" generationTool="odin-fmu fmu-build" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="OdinGuidance" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="OdinGuidance" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings (logged unless switched off)"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logEvents" description="Model events: fault onset (plant), funnel exit (controller)"/>
    <Category name="logCalls" description="Every FMI call with its arguments"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="100.0" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="eta_d[1]" valueReference="0" description="Desired pose [x, y, z, phi, theta, psi] (m, rad), paper Section 4.1 (6)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="eta_d[2]" valueReference="1" description="Desired pose [x, y, z, phi, theta, psi] (m, rad), paper Section 4.1 (6)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="eta_d[3]" valueReference="2" description="Desired pose [x, y, z, phi, theta, psi] (m, rad), paper Section 4.1 (6)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="eta_d[4]" valueReference="3" description="Desired pose [x, y, z, phi, theta, psi] (m, rad), paper Section 4.1 (6)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="eta_d[5]" valueReference="4" description="Desired pose [x, y, z, phi, theta, psi] (m, rad), paper Section 4.1 (6)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="eta_d[6]" valueReference="5" description="Desired pose [x, y, z, phi, theta, psi] (m, rad), paper Section 4.1 (6)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="eta_d_dot[1]" valueReference="6" description="Its time derivative (m/s, rad/s)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="eta_d_dot[2]" valueReference="7" description="Its time derivative (m/s, rad/s)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="eta_d_dot[3]" valueReference="8" description="Its time derivative (m/s, rad/s)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="eta_d_dot[4]" valueReference="9" description="Its time derivative (m/s, rad/s)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="eta_d_dot[5]" valueReference="10" description="Its time derivative (m/s, rad/s)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="eta_d_dot[6]" valueReference="11" description="Its time derivative (m/s, rad/s)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="eta_d_ddot[1]" valueReference="12" description="Its second time derivative (m/s2, rad/s2)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="eta_d_ddot[2]" valueReference="13" description="Its second time derivative (m/s2, rad/s2)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="eta_d_ddot[3]" valueReference="14" description="Its second time derivative (m/s2, rad/s2)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="eta_d_ddot[4]" valueReference="15" description="Its second time derivative (m/s2, rad/s2)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="eta_d_ddot[5]" valueReference="16" description="Its second time derivative (m/s2, rad/s2)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="eta_d_ddot[6]" valueReference="17" description="Its second time derivative (m/s2, rad/s2)" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="radius" valueReference="18" description="Radius r of the helix (paper Section 4.1 (6): 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="3.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="omega" valueReference="19" description="Angular rate w of the helix (paper: 0.15)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.15"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="heave_rate" valueReference="20" description="Heave rate v_z, z down (paper: -0.2: the reference rises)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="-0.2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies="" dependenciesKind=""/>
      <Unknown index="2" dependencies="" dependenciesKind=""/>
      <Unknown index="3" dependencies="" dependenciesKind=""/>
      <Unknown index="4" dependencies="" dependenciesKind=""/>
      <Unknown index="5" dependencies="" dependenciesKind=""/>
      <Unknown index="6" dependencies="" dependenciesKind=""/>
      <Unknown index="7" dependencies="" dependenciesKind=""/>
      <Unknown index="8" dependencies="" dependenciesKind=""/>
      <Unknown index="9" dependencies="" dependenciesKind=""/>
      <Unknown index="10" dependencies="" dependenciesKind=""/>
      <Unknown index="11" dependencies="" dependenciesKind=""/>
      <Unknown index="12" dependencies="" dependenciesKind=""/>
      <Unknown index="13" dependencies="" dependenciesKind=""/>
      <Unknown index="14" dependencies="" dependenciesKind=""/>
      <Unknown index="15" dependencies="" dependenciesKind=""/>
      <Unknown index="16" dependencies="" dependenciesKind=""/>
      <Unknown index="17" dependencies="" dependenciesKind=""/>
      <Unknown index="18" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1"/>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
