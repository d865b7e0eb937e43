<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="OdinAuv" guid="{df70fe91-0208-d545-c5fd-67c69fcf89a2}" description="ODIN AUV, 6 DOF (Fossen), eight thrusters with dead zone, saturation and a T2 fault, ocean current and measurement noise" author="odin-fmu" version="0.1.0" copyright="Copyright (c) 2026 the odin-fmu authors" license="MIT" generationTool="odin-fmu fmu-build" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="OdinAuv" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="OdinAuv" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.s2/m2">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="N.m.s2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m2/s2">
      <BaseUnit m="2" s="-2"/>
    </Unit>
    <Unit name="deg2/s2">
      <BaseUnit s="-2" rad="2" factor="0.0003046174197867086"/>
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
    <ScalarVariable name="u[1]" valueReference="0" description="Commanded thrust of T1..T8" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="u[2]" valueReference="1" description="Commanded thrust of T1..T8" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="u[3]" valueReference="2" description="Commanded thrust of T1..T8" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="u[4]" valueReference="3" description="Commanded thrust of T1..T8" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="u[5]" valueReference="4" description="Commanded thrust of T1..T8" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="u[6]" valueReference="5" description="Commanded thrust of T1..T8" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="u[7]" valueReference="6" description="Commanded thrust of T1..T8" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="u[8]" valueReference="7" description="Commanded thrust of T1..T8" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="eta[1]" valueReference="8" description="True pose [x, y, z, phi, theta, psi] (m, rad)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="eta[2]" valueReference="9" description="True pose [x, y, z, phi, theta, psi] (m, rad)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="eta[3]" valueReference="10" description="True pose [x, y, z, phi, theta, psi] (m, rad)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="eta[4]" valueReference="11" description="True pose [x, y, z, phi, theta, psi] (m, rad)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="eta[5]" valueReference="12" description="True pose [x, y, z, phi, theta, psi] (m, rad)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="eta[6]" valueReference="13" description="True pose [x, y, z, phi, theta, psi] (m, rad)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="nu[1]" valueReference="14" description="True body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="nu[2]" valueReference="15" description="True body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="nu[3]" valueReference="16" description="True body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="nu[4]" valueReference="17" description="True body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="nu[5]" valueReference="18" description="True body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="nu[6]" valueReference="19" description="True body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="eta_meas[1]" valueReference="20" description="Measured pose: eta + filtered noise" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="eta_meas[2]" valueReference="21" description="Measured pose: eta + filtered noise" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="eta_meas[3]" valueReference="22" description="Measured pose: eta + filtered noise" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="eta_meas[4]" valueReference="23" description="Measured pose: eta + filtered noise" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="eta_meas[5]" valueReference="24" description="Measured pose: eta + filtered noise" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="eta_meas[6]" valueReference="25" description="Measured pose: eta + filtered noise" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="nu_meas[1]" valueReference="26" description="Measured velocity: nu + filtered noise" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="nu_meas[2]" valueReference="27" description="Measured velocity: nu + filtered noise" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="nu_meas[3]" valueReference="28" description="Measured velocity: nu + filtered noise" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="nu_meas[4]" valueReference="29" description="Measured velocity: nu + filtered noise" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="nu_meas[5]" valueReference="30" description="Measured velocity: nu + filtered noise" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="nu_meas[6]" valueReference="31" description="Measured velocity: nu + filtered noise" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="u_s[1]" valueReference="32" description="Thrust after dead zone and saturation, before the fault" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="u_s[2]" valueReference="33" description="Thrust after dead zone and saturation, before the fault" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="u_s[3]" valueReference="34" description="Thrust after dead zone and saturation, before the fault" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="u_s[4]" valueReference="35" description="Thrust after dead zone and saturation, before the fault" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="u_s[5]" valueReference="36" description="Thrust after dead zone and saturation, before the fault" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="u_s[6]" valueReference="37" description="Thrust after dead zone and saturation, before the fault" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="u_s[7]" valueReference="38" description="Thrust after dead zone and saturation, before the fault" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="u_s[8]" valueReference="39" description="Thrust after dead zone and saturation, before the fault" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="m" valueReference="40" description="Mass (S1 substitute: often quoted ODIN mass)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="125.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="g" valueReference="41" description="Gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="B" valueReference="42" description="Buoyancy (S1: neutral, = m g)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="1226.25"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="x_g" valueReference="43" description="Centre of gravity x in body frame (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="y_g" valueReference="44" description="Centre of gravity y (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="z_g" valueReference="45" description="Centre of gravity z (S1: bottom-heavy)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="x_b" valueReference="46" description="Centre of buoyancy x (S1: origin at CB)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="y_b" valueReference="47" description="Centre of buoyancy y (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="z_b" valueReference="48" description="Centre of buoyancy z (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="I_x" valueReference="49" description="Moment of inertia about CG (S1: between solid sphere and shell)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="5.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="I_y" valueReference="50" description="Moment of inertia about CG (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="5.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="I_z" valueReference="51" description="Moment of inertia about CG (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="5.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="X_udot" valueReference="52" description="Added mass (S1: sphere, half the displaced mass)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="-62.5"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="Y_vdot" valueReference="53" description="Added mass (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="-62.5"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="Z_wdot" valueReference="54" description="Added mass (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="-62.5"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="K_pdot" valueReference="55" description="Added inertia (S1: ideal sphere, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="M_qdot" valueReference="56" description="Added inertia (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="N_rdot" valueReference="57" description="Added inertia (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="X_u" valueReference="58" description="Linear damping (S1: appendages, ducts)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="-20.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="Y_v" valueReference="59" description="Linear damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="-20.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="Z_w" valueReference="60" description="Linear damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="-20.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="K_p" valueReference="61" description="Linear damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="-5.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="M_q" valueReference="62" description="Linear damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="-5.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="N_r" valueReference="63" description="Linear damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="-5.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="X_uu" valueReference="64" description="Quadratic damping (S1: 0.5 rho C_D A, C_D = 1, r = 0.3076 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" start="-152.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="Y_vv" valueReference="65" description="Quadratic damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" start="-152.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="Z_ww" valueReference="66" description="Quadratic damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" start="-152.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="K_pp" valueReference="67" description="Quadratic damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2" start="-20.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="M_qq" valueReference="68" description="Quadratic damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2" start="-20.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="N_rr" valueReference="69" description="Quadratic damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2" start="-20.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="R" valueReference="70" description="Horizontal thruster lever (paper Section 4.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.381"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="R_z" valueReference="71" description="Yaw lever of the horizontal thrusters (paper Section 4.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.508"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="deadzone_pos" valueReference="72" description="Forward dead band (paper Section 4.1 (2))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="10.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="deadzone_neg" valueReference="73" description="Reverse dead band magnitude (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="15.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="saturation_pos" valueReference="74" description="Largest forward thrust (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="150.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="saturation_neg" valueReference="75" description="Largest reverse thrust magnitude (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="100.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="fault_thruster" valueReference="76" description="Faulty thruster, 1-based (paper: T2)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="2"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="fault_t_start" valueReference="77" description="Fault onset (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="20.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="fault_t_full" valueReference="78" description="End of the loss ramp (interpretation of the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="50.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="fault_k_final" valueReference="79" description="Final loss of effectiveness (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.29"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="fault_ripple" valueReference="80" description="Ripple amplitude of the loss (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.01"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="fault_ripple_omega" valueReference="81" description="Ripple frequency (paper: pi/5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.6283185307179586"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="current_mu" valueReference="82" description="Gauss-Markov rate of the current speed (interpretation)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="2.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="current_w_mean" valueReference="83" description="Mean of the speed's driving noise (paper: 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="1.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="current_w_variance" valueReference="84" description="Variance of the speed's driving noise (paper: 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s2" start="2.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="current_phase_variance" valueReference="85" description="Variance of the direction's driving noise (paper: 50)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="deg2/s2" start="50.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="current_v_max" valueReference="86" description="Speed limit of the current (interpretation)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="1.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="current_v0" valueReference="87" description="Initial current speed (interpretation: 1/mu)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.5"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="current_psi0" valueReference="88" description="Initial current direction (interpretation)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="current_sample_time" valueReference="89" description="Sample time of the current process (interpretation)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="noise_eta_variance" valueReference="90" description="Variance of the white noise on eta, m2 or rad2 (paper: 0.05)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.05"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="noise_eta_cutoff" valueReference="91" description="Low-pass cut-off on eta (paper: 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="2.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="noise_nu_variance" valueReference="92" description="Variance of the white noise on nu, m2/s2 or rad2/s2 (paper: 0.01)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.01"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="noise_nu_cutoff" valueReference="93" description="Low-pass cut-off on nu (paper: 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="1.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="noise_sample_time" valueReference="94" description="Sample time of the noise (interpretation)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="eta0[1]" valueReference="95" description="Initial x (paper Section 4.1 (7))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="eta0[2]" valueReference="96" description="Initial y (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="eta0[3]" valueReference="97" description="Initial z (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="eta0[4]" valueReference="98" description="Initial roll (paper: pi/18)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.17453292519943295"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="eta0[5]" valueReference="99" description="Initial pitch (paper: pi/18)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.17453292519943295"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="eta0[6]" valueReference="100" description="Initial yaw (paper: pi/9)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.3490658503988659"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="eta_dot0[1]" valueReference="101" description="Initial x rate (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.04"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="eta_dot0[2]" valueReference="102" description="Initial y rate (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.04"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="eta_dot0[3]" valueReference="103" description="Initial z rate (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.04"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="eta_dot0[4]" valueReference="104" description="Initial roll rate (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.02"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="eta_dot0[5]" valueReference="105" description="Initial pitch rate (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.02"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="eta_dot0[6]" valueReference="106" description="Initial yaw rate (paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.02"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="solver_step" valueReference="107" description="RK4 step inside each communication step (interpretation)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="noise_seed" valueReference="108" description="Seed of measurement noise and current" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="noise_enabled" valueReference="109" description="Measurement noise on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="current_enabled" valueReference="110" description="Ocean current on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="fault_enabled" valueReference="111" description="T2 fault on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="noise_reading" valueReference="112" description="What the noise variances mean: 1 variance of each white sample, 2 spectral density, 3 variance of the filtered noise (interpretation)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="noise_channels" valueReference="113" description="Signals that carry noise, bit i-1 for eta[i] (i &lt;= 6) and bit i+5 for nu[i] (4095: all)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4095" start="4095"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="noise_filter" valueReference="114" description="Low-pass discretisation: 1 exact for a held input, 2 explicit Euler (interpretation)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="der(eta[1])" valueReference="115" description="Time derivative of eta[1]" causality="local" variability="continuous">
      <Real derivative="9" unit="m/s"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="der(eta[2])" valueReference="116" description="Time derivative of eta[2]" causality="local" variability="continuous">
      <Real derivative="10" unit="m/s"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="der(eta[3])" valueReference="117" description="Time derivative of eta[3]" causality="local" variability="continuous">
      <Real derivative="11" unit="m/s"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="der(eta[4])" valueReference="118" description="Time derivative of eta[4]" causality="local" variability="continuous">
      <Real derivative="12" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="der(eta[5])" valueReference="119" description="Time derivative of eta[5]" causality="local" variability="continuous">
      <Real derivative="13" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="der(eta[6])" valueReference="120" description="Time derivative of eta[6]" causality="local" variability="continuous">
      <Real derivative="14" unit="rad/s"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="der(nu[1])" valueReference="121" description="Time derivative of nu[1]" causality="local" variability="continuous">
      <Real derivative="15" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="der(nu[2])" valueReference="122" description="Time derivative of nu[2]" causality="local" variability="continuous">
      <Real derivative="16" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="der(nu[3])" valueReference="123" description="Time derivative of nu[3]" causality="local" variability="continuous">
      <Real derivative="17" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="der(nu[4])" valueReference="124" description="Time derivative of nu[4]" causality="local" variability="continuous">
      <Real derivative="18" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="der(nu[5])" valueReference="125" description="Time derivative of nu[5]" causality="local" variability="continuous">
      <Real derivative="19" unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="der(nu[6])" valueReference="126" description="Time derivative of nu[6]" causality="local" variability="continuous">
      <Real derivative="20" unit="rad/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="19" dependencies="" dependenciesKind=""/>
      <Unknown index="20" dependencies="" dependenciesKind=""/>
      <Unknown index="21" dependencies="" dependenciesKind=""/>
      <Unknown index="22" dependencies="" dependenciesKind=""/>
      <Unknown index="23" dependencies="" dependenciesKind=""/>
      <Unknown index="24" dependencies="" dependenciesKind=""/>
      <Unknown index="25" dependencies="" dependenciesKind=""/>
      <Unknown index="26" dependencies="" dependenciesKind=""/>
      <Unknown index="27" dependencies="" dependenciesKind=""/>
      <Unknown index="28" dependencies="" dependenciesKind=""/>
      <Unknown index="29" dependencies="" dependenciesKind=""/>
      <Unknown index="30" dependencies="" dependenciesKind=""/>
      <Unknown index="31" dependencies="" dependenciesKind=""/>
      <Unknown index="32" dependencies="" dependenciesKind=""/>
      <Unknown index="33" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="34" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="35" dependencies="3" dependenciesKind="dependent"/>
      <Unknown index="36" dependencies="4" dependenciesKind="dependent"/>
      <Unknown index="37" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="38" dependencies="6" dependenciesKind="dependent"/>
      <Unknown index="39" dependencies="7" dependenciesKind="dependent"/>
      <Unknown index="40" dependencies="8" dependenciesKind="dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="116" dependencies="12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="118" dependencies="12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="119" dependencies="12 13 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="120" dependencies="12 13 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="121" dependencies="12 13 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies="12 13 14 15 16 17 18 19 20 1 2 3 4 5 6 7 8" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="12 13 14 15 16 17 18 19 20 1 2 3 4 5 6 7 8" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="124" dependencies="12 13 14 15 16 17 18 19 20 1 2 3 4 5 6 7 8" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="12 13 14 15 16 17 18 19 20 1 2 3 4 5 6 7 8" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="12 13 14 15 16 17 18 19 20 1 2 3 4 5 6 7 8" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="12 13 14 15 16 17 18 19 20 1 2 3 4 5 6 7 8" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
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
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
