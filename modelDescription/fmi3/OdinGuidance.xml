<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="OdinGuidance" instantiationToken="{9681cb53-c429-55ac-347a-12894fff7cbd}" description="Guidance block for the ODIN AUV: the desired trajectory of J. Mar. Sci. Eng. 2023 Section 4.1 (6), for a RegionTrackingController with reference = 2" author="odin-fmu" version="0.1.0" copyright="Copyright (c) 2026 the odin-fmu authors" license="MIT" generationTool="odin-fmu fmu-build" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="OdinGuidance" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="OdinGuidance" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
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
  <TypeDefinitions>
    <Float64Type name="Float64_s" unit="s"/>
    <Float64Type name="Float64_m" unit="m"/>
    <Float64Type name="Float64_rad" unit="rad"/>
    <Float64Type name="Float64_m_per_s" unit="m/s"/>
    <Float64Type name="Float64_m_per_s2" unit="m/s2"/>
    <Float64Type name="Float64_rad_per_s" unit="rad/s"/>
    <Float64Type name="Float64_rad_per_s2" unit="rad/s2"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings (logged unless switched off)"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logEvents" description="Model events: fault onset (plant), funnel exit (controller)"/>
    <Category name="logCalls" description="Every FMI call with its arguments"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="100" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="1000000" description="Simulation time" causality="independent" variability="continuous" declaredType="Float64_s"/>
    <Float64 name="eta_d[1]" valueReference="0" description="Desired pose [x, y, z, phi, theta, psi] (m, rad), paper Section 4.1 (6)" causality="output" variability="continuous" declaredType="Float64_m"/>
    <Float64 name="eta_d[2]" valueReference="1" description="Desired pose [x, y, z, phi, theta, psi] (m, rad), paper Section 4.1 (6)" causality="output" variability="continuous" declaredType="Float64_m"/>
    <Float64 name="eta_d[3]" valueReference="2" description="Desired pose [x, y, z, phi, theta, psi] (m, rad), paper Section 4.1 (6)" causality="output" variability="continuous" declaredType="Float64_m"/>
    <Float64 name="eta_d[4]" valueReference="3" description="Desired pose [x, y, z, phi, theta, psi] (m, rad), paper Section 4.1 (6)" causality="output" variability="continuous" declaredType="Float64_rad"/>
    <Float64 name="eta_d[5]" valueReference="4" description="Desired pose [x, y, z, phi, theta, psi] (m, rad), paper Section 4.1 (6)" causality="output" variability="continuous" declaredType="Float64_rad"/>
    <Float64 name="eta_d[6]" valueReference="5" description="Desired pose [x, y, z, phi, theta, psi] (m, rad), paper Section 4.1 (6)" causality="output" variability="continuous" declaredType="Float64_rad"/>
    <Float64 name="eta_d_dot[1]" valueReference="6" description="Its time derivative (m/s, rad/s)" causality="output" variability="continuous" declaredType="Float64_m_per_s"/>
    <Float64 name="eta_d_dot[2]" valueReference="7" description="Its time derivative (m/s, rad/s)" causality="output" variability="continuous" declaredType="Float64_m_per_s"/>
    <Float64 name="eta_d_dot[3]" valueReference="8" description="Its time derivative (m/s, rad/s)" causality="output" variability="continuous" declaredType="Float64_m_per_s"/>
    <Float64 name="eta_d_dot[4]" valueReference="9" description="Its time derivative (m/s, rad/s)" causality="output" variability="continuous" declaredType="Float64_rad_per_s"/>
    <Float64 name="eta_d_dot[5]" valueReference="10" description="Its time derivative (m/s, rad/s)" causality="output" variability="continuous" declaredType="Float64_rad_per_s"/>
    <Float64 name="eta_d_dot[6]" valueReference="11" description="Its time derivative (m/s, rad/s)" causality="output" variability="continuous" declaredType="Float64_rad_per_s"/>
    <Float64 name="eta_d_ddot[1]" valueReference="12" description="Its second time derivative (m/s2, rad/s2)" causality="output" variability="continuous" declaredType="Float64_m_per_s2"/>
    <Float64 name="eta_d_ddot[2]" valueReference="13" description="Its second time derivative (m/s2, rad/s2)" causality="output" variability="continuous" declaredType="Float64_m_per_s2"/>
    <Float64 name="eta_d_ddot[3]" valueReference="14" description="Its second time derivative (m/s2, rad/s2)" causality="output" variability="continuous" declaredType="Float64_m_per_s2"/>
    <Float64 name="eta_d_ddot[4]" valueReference="15" description="Its second time derivative (m/s2, rad/s2)" causality="output" variability="continuous" declaredType="Float64_rad_per_s2"/>
    <Float64 name="eta_d_ddot[5]" valueReference="16" description="Its second time derivative (m/s2, rad/s2)" causality="output" variability="continuous" declaredType="Float64_rad_per_s2"/>
    <Float64 name="eta_d_ddot[6]" valueReference="17" description="Its second time derivative (m/s2, rad/s2)" causality="output" variability="continuous" declaredType="Float64_rad_per_s2"/>
    <Float64 name="radius" valueReference="18" description="Radius r of the helix (paper Section 4.1 (6): 3)" causality="parameter" variability="fixed" declaredType="Float64_m" start="3" initial="exact"/>
    <Float64 name="omega" valueReference="19" description="Angular rate w of the helix (paper: 0.15)" causality="parameter" variability="fixed" declaredType="Float64_rad_per_s" start="0.15" initial="exact"/>
    <Float64 name="heave_rate" valueReference="20" description="Heave rate v_z, z down (paper: -0.2: the reference rises)" causality="parameter" variability="fixed" declaredType="Float64_m_per_s" start="-0.2" initial="exact"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="0" dependencies="1000000" dependenciesKind="dependent"/>
    <Output valueReference="1" dependencies="1000000" dependenciesKind="dependent"/>
    <Output valueReference="2" dependencies="1000000" dependenciesKind="dependent"/>
    <Output valueReference="3" dependencies="1000000" dependenciesKind="dependent"/>
    <Output valueReference="4" dependencies="1000000" dependenciesKind="dependent"/>
    <Output valueReference="5" dependencies="1000000" dependenciesKind="dependent"/>
    <Output valueReference="6" dependencies="1000000" dependenciesKind="dependent"/>
    <Output valueReference="7" dependencies="1000000" dependenciesKind="dependent"/>
    <Output valueReference="8" dependencies="1000000" dependenciesKind="dependent"/>
    <Output valueReference="9" dependencies="1000000" dependenciesKind="dependent"/>
    <Output valueReference="10" dependencies="1000000" dependenciesKind="dependent"/>
    <Output valueReference="11" dependencies="1000000" dependenciesKind="dependent"/>
    <Output valueReference="12" dependencies="1000000" dependenciesKind="dependent"/>
    <Output valueReference="13" dependencies="1000000" dependenciesKind="dependent"/>
    <Output valueReference="14" dependencies="1000000" dependenciesKind="dependent"/>
    <Output valueReference="15" dependencies="1000000" dependenciesKind="dependent"/>
    <Output valueReference="16" dependencies="1000000" dependenciesKind="dependent"/>
    <Output valueReference="17" dependencies="1000000" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="0"/>
    <InitialUnknown valueReference="1"/>
    <InitialUnknown valueReference="2"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
  </ModelStructure>
</fmiModelDescription>
