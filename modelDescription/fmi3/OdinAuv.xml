<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="OdinAuv" instantiationToken="{df70fe91-0208-d545-c5fd-67c69fcf89a2}" description="ODIN AUV, 6 DOF (Fossen), eight thrusters with dead zone, saturation and a T2 fault, ocean current and measurement noise" author="odin-fmu" version="0.1.0" copyright="Copyright (c) 2026 the odin-fmu authors" license="MIT" generationTool="odin-fmu fmu-build" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="OdinAuv" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="OdinAuv" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
  <TypeDefinitions>
    <Float64Type name="Float64_1" unit="1"/>
    <Float64Type name="Float64_s" unit="s"/>
    <Float64Type name="Float64_1_per_s" unit="1/s"/>
    <Float64Type name="Float64_m" unit="m"/>
    <Float64Type name="Float64_rad" unit="rad"/>
    <Float64Type name="Float64_m_per_s" unit="m/s"/>
    <Float64Type name="Float64_m_per_s2" unit="m/s2"/>
    <Float64Type name="Float64_rad_per_s" unit="rad/s"/>
    <Float64Type name="Float64_rad_per_s2" unit="rad/s2"/>
    <Float64Type name="Float64_kg" unit="kg"/>
    <Float64Type name="Float64_kg_m2" unit="kg.m2"/>
    <Float64Type name="Float64_N" unit="N"/>
    <Float64Type name="Float64_N_s_per_m" unit="N.s/m"/>
    <Float64Type name="Float64_N_s2_per_m2" unit="N.s2/m2"/>
    <Float64Type name="Float64_N_m_s" unit="N.m.s"/>
    <Float64Type name="Float64_N_m_s2" unit="N.m.s2"/>
    <Float64Type name="Float64_m2_per_s2" unit="m2/s2"/>
    <Float64Type name="Float64_deg2_per_s2" unit="deg2/s2"/>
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
    <Float64 name="u" valueReference="0" description="Commanded thrust of T1..T8" causality="input" variability="continuous" declaredType="Float64_N" start="0 0 0 0 0 0 0 0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="eta[1]" valueReference="8" description="True pose [x, y, z, phi, theta, psi] (m, rad)" causality="output" variability="continuous" declaredType="Float64_m"/>
    <Float64 name="eta[2]" valueReference="9" description="True pose [x, y, z, phi, theta, psi] (m, rad)" causality="output" variability="continuous" declaredType="Float64_m"/>
    <Float64 name="eta[3]" valueReference="10" description="True pose [x, y, z, phi, theta, psi] (m, rad)" causality="output" variability="continuous" declaredType="Float64_m"/>
    <Float64 name="eta[4]" valueReference="11" description="True pose [x, y, z, phi, theta, psi] (m, rad)" causality="output" variability="continuous" declaredType="Float64_rad"/>
    <Float64 name="eta[5]" valueReference="12" description="True pose [x, y, z, phi, theta, psi] (m, rad)" causality="output" variability="continuous" declaredType="Float64_rad"/>
    <Float64 name="eta[6]" valueReference="13" description="True pose [x, y, z, phi, theta, psi] (m, rad)" causality="output" variability="continuous" declaredType="Float64_rad"/>
    <Float64 name="nu[1]" valueReference="14" description="True body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="output" variability="continuous" declaredType="Float64_m_per_s"/>
    <Float64 name="nu[2]" valueReference="15" description="True body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="output" variability="continuous" declaredType="Float64_m_per_s"/>
    <Float64 name="nu[3]" valueReference="16" description="True body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="output" variability="continuous" declaredType="Float64_m_per_s"/>
    <Float64 name="nu[4]" valueReference="17" description="True body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="output" variability="continuous" declaredType="Float64_rad_per_s"/>
    <Float64 name="nu[5]" valueReference="18" description="True body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="output" variability="continuous" declaredType="Float64_rad_per_s"/>
    <Float64 name="nu[6]" valueReference="19" description="True body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="output" variability="continuous" declaredType="Float64_rad_per_s"/>
    <Float64 name="eta_meas[1]" valueReference="20" description="Measured pose: eta + filtered noise" causality="output" variability="continuous" declaredType="Float64_m"/>
    <Float64 name="eta_meas[2]" valueReference="21" description="Measured pose: eta + filtered noise" causality="output" variability="continuous" declaredType="Float64_m"/>
    <Float64 name="eta_meas[3]" valueReference="22" description="Measured pose: eta + filtered noise" causality="output" variability="continuous" declaredType="Float64_m"/>
    <Float64 name="eta_meas[4]" valueReference="23" description="Measured pose: eta + filtered noise" causality="output" variability="continuous" declaredType="Float64_rad"/>
    <Float64 name="eta_meas[5]" valueReference="24" description="Measured pose: eta + filtered noise" causality="output" variability="continuous" declaredType="Float64_rad"/>
    <Float64 name="eta_meas[6]" valueReference="25" description="Measured pose: eta + filtered noise" causality="output" variability="continuous" declaredType="Float64_rad"/>
    <Float64 name="nu_meas[1]" valueReference="26" description="Measured velocity: nu + filtered noise" causality="output" variability="continuous" declaredType="Float64_m_per_s"/>
    <Float64 name="nu_meas[2]" valueReference="27" description="Measured velocity: nu + filtered noise" causality="output" variability="continuous" declaredType="Float64_m_per_s"/>
    <Float64 name="nu_meas[3]" valueReference="28" description="Measured velocity: nu + filtered noise" causality="output" variability="continuous" declaredType="Float64_m_per_s"/>
    <Float64 name="nu_meas[4]" valueReference="29" description="Measured velocity: nu + filtered noise" causality="output" variability="continuous" declaredType="Float64_rad_per_s"/>
    <Float64 name="nu_meas[5]" valueReference="30" description="Measured velocity: nu + filtered noise" causality="output" variability="continuous" declaredType="Float64_rad_per_s"/>
    <Float64 name="nu_meas[6]" valueReference="31" description="Measured velocity: nu + filtered noise" causality="output" variability="continuous" declaredType="Float64_rad_per_s"/>
    <Float64 name="u_s" valueReference="32" description="Thrust after dead zone and saturation, before the fault" causality="output" variability="continuous" declaredType="Float64_N">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="m" valueReference="40" description="Mass (S1 substitute: often quoted ODIN mass)" causality="parameter" variability="fixed" declaredType="Float64_kg" start="125" initial="exact"/>
    <Float64 name="g" valueReference="41" description="Gravity" causality="parameter" variability="fixed" declaredType="Float64_m_per_s2" start="9.81" initial="exact"/>
    <Float64 name="B" valueReference="42" description="Buoyancy (S1: neutral, = m g)" causality="parameter" variability="fixed" declaredType="Float64_N" start="1226.25" initial="exact"/>
    <Float64 name="x_g" valueReference="43" description="Centre of gravity x in body frame (S1)" causality="parameter" variability="fixed" declaredType="Float64_m" start="0" initial="exact"/>
    <Float64 name="y_g" valueReference="44" description="Centre of gravity y (S1)" causality="parameter" variability="fixed" declaredType="Float64_m" start="0" initial="exact"/>
    <Float64 name="z_g" valueReference="45" description="Centre of gravity z (S1: bottom-heavy)" causality="parameter" variability="fixed" declaredType="Float64_m" start="0.05" initial="exact"/>
    <Float64 name="x_b" valueReference="46" description="Centre of buoyancy x (S1: origin at CB)" causality="parameter" variability="fixed" declaredType="Float64_m" start="0" initial="exact"/>
    <Float64 name="y_b" valueReference="47" description="Centre of buoyancy y (S1)" causality="parameter" variability="fixed" declaredType="Float64_m" start="0" initial="exact"/>
    <Float64 name="z_b" valueReference="48" description="Centre of buoyancy z (S1)" causality="parameter" variability="fixed" declaredType="Float64_m" start="0" initial="exact"/>
    <Float64 name="I_x" valueReference="49" description="Moment of inertia about CG (S1: between solid sphere and shell)" causality="parameter" variability="fixed" declaredType="Float64_kg_m2" start="5" initial="exact"/>
    <Float64 name="I_y" valueReference="50" description="Moment of inertia about CG (S1)" causality="parameter" variability="fixed" declaredType="Float64_kg_m2" start="5" initial="exact"/>
    <Float64 name="I_z" valueReference="51" description="Moment of inertia about CG (S1)" causality="parameter" variability="fixed" declaredType="Float64_kg_m2" start="5" initial="exact"/>
    <Float64 name="X_udot" valueReference="52" description="Added mass (S1: sphere, half the displaced mass)" causality="parameter" variability="fixed" declaredType="Float64_kg" start="-62.5" initial="exact"/>
    <Float64 name="Y_vdot" valueReference="53" description="Added mass (S1)" causality="parameter" variability="fixed" declaredType="Float64_kg" start="-62.5" initial="exact"/>
    <Float64 name="Z_wdot" valueReference="54" description="Added mass (S1)" causality="parameter" variability="fixed" declaredType="Float64_kg" start="-62.5" initial="exact"/>
    <Float64 name="K_pdot" valueReference="55" description="Added inertia (S1: ideal sphere, 0)" causality="parameter" variability="fixed" declaredType="Float64_kg_m2" start="0" initial="exact"/>
    <Float64 name="M_qdot" valueReference="56" description="Added inertia (S1)" causality="parameter" variability="fixed" declaredType="Float64_kg_m2" start="0" initial="exact"/>
    <Float64 name="N_rdot" valueReference="57" description="Added inertia (S1)" causality="parameter" variability="fixed" declaredType="Float64_kg_m2" start="0" initial="exact"/>
    <Float64 name="X_u" valueReference="58" description="Linear damping (S1: appendages, ducts)" causality="parameter" variability="fixed" declaredType="Float64_N_s_per_m" start="-20" initial="exact"/>
    <Float64 name="Y_v" valueReference="59" description="Linear damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_s_per_m" start="-20" initial="exact"/>
    <Float64 name="Z_w" valueReference="60" description="Linear damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_s_per_m" start="-20" initial="exact"/>
    <Float64 name="K_p" valueReference="61" description="Linear damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_m_s" start="-5" initial="exact"/>
    <Float64 name="M_q" valueReference="62" description="Linear damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_m_s" start="-5" initial="exact"/>
    <Float64 name="N_r" valueReference="63" description="Linear damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_m_s" start="-5" initial="exact"/>
    <Float64 name="X_uu" valueReference="64" description="Quadratic damping (S1: 0.5 rho C_D A, C_D = 1, r = 0.3076 m)" causality="parameter" variability="fixed" declaredType="Float64_N_s2_per_m2" start="-152" initial="exact"/>
    <Float64 name="Y_vv" valueReference="65" description="Quadratic damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_s2_per_m2" start="-152" initial="exact"/>
    <Float64 name="Z_ww" valueReference="66" description="Quadratic damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_s2_per_m2" start="-152" initial="exact"/>
    <Float64 name="K_pp" valueReference="67" description="Quadratic damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_m_s2" start="-20" initial="exact"/>
    <Float64 name="M_qq" valueReference="68" description="Quadratic damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_m_s2" start="-20" initial="exact"/>
    <Float64 name="N_rr" valueReference="69" description="Quadratic damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_m_s2" start="-20" initial="exact"/>
    <Float64 name="R" valueReference="70" description="Horizontal thruster lever (paper Section 4.1)" causality="parameter" variability="fixed" declaredType="Float64_m" start="0.381" initial="exact"/>
    <Float64 name="R_z" valueReference="71" description="Yaw lever of the horizontal thrusters (paper Section 4.1)" causality="parameter" variability="fixed" declaredType="Float64_m" start="0.508" initial="exact"/>
    <Float64 name="deadzone_pos" valueReference="72" description="Forward dead band (paper Section 4.1 (2))" causality="parameter" variability="fixed" declaredType="Float64_N" start="10" initial="exact"/>
    <Float64 name="deadzone_neg" valueReference="73" description="Reverse dead band magnitude (paper)" causality="parameter" variability="fixed" declaredType="Float64_N" start="15" initial="exact"/>
    <Float64 name="saturation_pos" valueReference="74" description="Largest forward thrust (paper)" causality="parameter" variability="fixed" declaredType="Float64_N" start="150" initial="exact"/>
    <Float64 name="saturation_neg" valueReference="75" description="Largest reverse thrust magnitude (paper)" causality="parameter" variability="fixed" declaredType="Float64_N" start="100" initial="exact"/>
    <Int32 name="fault_thruster" valueReference="76" description="Faulty thruster, 1-based (paper: T2)" causality="parameter" variability="fixed" start="2" initial="exact" min="1" max="8"/>
    <Float64 name="fault_t_start" valueReference="77" description="Fault onset (paper)" causality="parameter" variability="fixed" declaredType="Float64_s" start="20" initial="exact"/>
    <Float64 name="fault_t_full" valueReference="78" description="End of the loss ramp (interpretation of the paper)" causality="parameter" variability="fixed" declaredType="Float64_s" start="50" initial="exact"/>
    <Float64 name="fault_k_final" valueReference="79" description="Final loss of effectiveness (paper)" causality="parameter" variability="fixed" declaredType="Float64_1" start="0.29" initial="exact"/>
    <Float64 name="fault_ripple" valueReference="80" description="Ripple amplitude of the loss (paper)" causality="parameter" variability="fixed" declaredType="Float64_1" start="0.01" initial="exact"/>
    <Float64 name="fault_ripple_omega" valueReference="81" description="Ripple frequency (paper: pi/5)" causality="parameter" variability="fixed" declaredType="Float64_rad_per_s" start="0.6283185307179586" initial="exact"/>
    <Float64 name="current_mu" valueReference="82" description="Gauss-Markov rate of the current speed (interpretation)" causality="parameter" variability="fixed" declaredType="Float64_1_per_s" start="2" initial="exact"/>
    <Float64 name="current_w_mean" valueReference="83" description="Mean of the speed&apos;s driving noise (paper: 1)" causality="parameter" variability="fixed" declaredType="Float64_m_per_s2" start="1" initial="exact"/>
    <Float64 name="current_w_variance" valueReference="84" description="Variance of the speed&apos;s driving noise (paper: 2)" causality="parameter" variability="fixed" declaredType="Float64_m2_per_s2" start="2" initial="exact"/>
    <Float64 name="current_phase_variance" valueReference="85" description="Variance of the direction&apos;s driving noise (paper: 50)" causality="parameter" variability="fixed" declaredType="Float64_deg2_per_s2" start="50" initial="exact"/>
    <Float64 name="current_v_max" valueReference="86" description="Speed limit of the current (interpretation)" causality="parameter" variability="fixed" declaredType="Float64_m_per_s" start="1" initial="exact"/>
    <Float64 name="current_v0" valueReference="87" description="Initial current speed (interpretation: 1/mu)" causality="parameter" variability="fixed" declaredType="Float64_m_per_s" start="0.5" initial="exact"/>
    <Float64 name="current_psi0" valueReference="88" description="Initial current direction (interpretation)" causality="parameter" variability="fixed" declaredType="Float64_rad" start="0" initial="exact"/>
    <Float64 name="current_sample_time" valueReference="89" description="Sample time of the current process (interpretation)" causality="parameter" variability="fixed" declaredType="Float64_s" start="0.01" initial="exact"/>
    <Float64 name="noise_eta_variance" valueReference="90" description="Variance of the white noise on eta, m2 or rad2 (paper: 0.05)" causality="parameter" variability="fixed" declaredType="Float64_1" start="0.05" initial="exact"/>
    <Float64 name="noise_eta_cutoff" valueReference="91" description="Low-pass cut-off on eta (paper: 2)" causality="parameter" variability="fixed" declaredType="Float64_rad_per_s" start="2" initial="exact"/>
    <Float64 name="noise_nu_variance" valueReference="92" description="Variance of the white noise on nu, m2/s2 or rad2/s2 (paper: 0.01)" causality="parameter" variability="fixed" declaredType="Float64_1" start="0.01" initial="exact"/>
    <Float64 name="noise_nu_cutoff" valueReference="93" description="Low-pass cut-off on nu (paper: 1)" causality="parameter" variability="fixed" declaredType="Float64_rad_per_s" start="1" initial="exact"/>
    <Float64 name="noise_sample_time" valueReference="94" description="Sample time of the noise (interpretation)" causality="parameter" variability="fixed" declaredType="Float64_s" start="0.01" initial="exact"/>
    <Float64 name="eta0[1]" valueReference="95" description="Initial x (paper Section 4.1 (7))" causality="parameter" variability="fixed" declaredType="Float64_m" start="1" initial="exact"/>
    <Float64 name="eta0[2]" valueReference="96" description="Initial y (paper)" causality="parameter" variability="fixed" declaredType="Float64_m" start="1" initial="exact"/>
    <Float64 name="eta0[3]" valueReference="97" description="Initial z (paper)" causality="parameter" variability="fixed" declaredType="Float64_m" start="-1" initial="exact"/>
    <Float64 name="eta0[4]" valueReference="98" description="Initial roll (paper: pi/18)" causality="parameter" variability="fixed" declaredType="Float64_rad" start="0.17453292519943295" initial="exact"/>
    <Float64 name="eta0[5]" valueReference="99" description="Initial pitch (paper: pi/18)" causality="parameter" variability="fixed" declaredType="Float64_rad" start="0.17453292519943295" initial="exact"/>
    <Float64 name="eta0[6]" valueReference="100" description="Initial yaw (paper: pi/9)" causality="parameter" variability="fixed" declaredType="Float64_rad" start="0.3490658503988659" initial="exact"/>
    <Float64 name="eta_dot0[1]" valueReference="101" description="Initial x rate (paper)" causality="parameter" variability="fixed" declaredType="Float64_m_per_s" start="0.04" initial="exact"/>
    <Float64 name="eta_dot0[2]" valueReference="102" description="Initial y rate (paper)" causality="parameter" variability="fixed" declaredType="Float64_m_per_s" start="0.04" initial="exact"/>
    <Float64 name="eta_dot0[3]" valueReference="103" description="Initial z rate (paper)" causality="parameter" variability="fixed" declaredType="Float64_m_per_s" start="0.04" initial="exact"/>
    <Float64 name="eta_dot0[4]" valueReference="104" description="Initial roll rate (paper)" causality="parameter" variability="fixed" declaredType="Float64_rad_per_s" start="0.02" initial="exact"/>
    <Float64 name="eta_dot0[5]" valueReference="105" description="Initial pitch rate (paper)" causality="parameter" variability="fixed" declaredType="Float64_rad_per_s" start="0.02" initial="exact"/>
    <Float64 name="eta_dot0[6]" valueReference="106" description="Initial yaw rate (paper)" causality="parameter" variability="fixed" declaredType="Float64_rad_per_s" start="0.02" initial="exact"/>
    <Float64 name="solver_step" valueReference="107" description="RK4 step inside each communication step (interpretation)" causality="parameter" variability="fixed" declaredType="Float64_s" start="0.001" initial="exact"/>
    <Int32 name="noise_seed" valueReference="108" description="Seed of measurement noise and current" causality="parameter" variability="fixed" start="1" initial="exact"/>
    <Boolean name="noise_enabled" valueReference="109" description="Measurement noise on" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="current_enabled" valueReference="110" description="Ocean current on" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="fault_enabled" valueReference="111" description="T2 fault on" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Int32 name="noise_reading" valueReference="112" description="What the noise variances mean: 1 variance of each white sample, 2 spectral density, 3 variance of the filtered noise (interpretation)" causality="parameter" variability="fixed" start="1" initial="exact" min="1" max="3"/>
    <Int32 name="noise_channels" valueReference="113" description="Signals that carry noise, bit i-1 for eta[i] (i &lt;= 6) and bit i+5 for nu[i] (4095: all)" causality="parameter" variability="fixed" start="4095" initial="exact" min="0" max="4095"/>
    <Int32 name="noise_filter" valueReference="114" description="Low-pass discretisation: 1 exact for a held input, 2 explicit Euler (interpretation)" causality="parameter" variability="fixed" start="1" initial="exact" min="1" max="2"/>
    <Float64 name="der(eta[1])" valueReference="115" description="Time derivative of eta[1]" causality="local" variability="continuous" declaredType="Float64_m_per_s" derivative="8"/>
    <Float64 name="der(eta[2])" valueReference="116" description="Time derivative of eta[2]" causality="local" variability="continuous" declaredType="Float64_m_per_s" derivative="9"/>
    <Float64 name="der(eta[3])" valueReference="117" description="Time derivative of eta[3]" causality="local" variability="continuous" declaredType="Float64_m_per_s" derivative="10"/>
    <Float64 name="der(eta[4])" valueReference="118" description="Time derivative of eta[4]" causality="local" variability="continuous" declaredType="Float64_rad_per_s" derivative="11"/>
    <Float64 name="der(eta[5])" valueReference="119" description="Time derivative of eta[5]" causality="local" variability="continuous" declaredType="Float64_rad_per_s" derivative="12"/>
    <Float64 name="der(eta[6])" valueReference="120" description="Time derivative of eta[6]" causality="local" variability="continuous" declaredType="Float64_rad_per_s" derivative="13"/>
    <Float64 name="der(nu[1])" valueReference="121" description="Time derivative of nu[1]" causality="local" variability="continuous" declaredType="Float64_m_per_s2" derivative="14"/>
    <Float64 name="der(nu[2])" valueReference="122" description="Time derivative of nu[2]" causality="local" variability="continuous" declaredType="Float64_m_per_s2" derivative="15"/>
    <Float64 name="der(nu[3])" valueReference="123" description="Time derivative of nu[3]" causality="local" variability="continuous" declaredType="Float64_m_per_s2" derivative="16"/>
    <Float64 name="der(nu[4])" valueReference="124" description="Time derivative of nu[4]" causality="local" variability="continuous" declaredType="Float64_rad_per_s2" derivative="17"/>
    <Float64 name="der(nu[5])" valueReference="125" description="Time derivative of nu[5]" causality="local" variability="continuous" declaredType="Float64_rad_per_s2" derivative="18"/>
    <Float64 name="der(nu[6])" valueReference="126" description="Time derivative of nu[6]" causality="local" variability="continuous" declaredType="Float64_rad_per_s2" derivative="19"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="8" dependencies="" dependenciesKind=""/>
    <Output valueReference="9" dependencies="" dependenciesKind=""/>
    <Output valueReference="10" dependencies="" dependenciesKind=""/>
    <Output valueReference="11" dependencies="" dependenciesKind=""/>
    <Output valueReference="12" dependencies="" dependenciesKind=""/>
    <Output valueReference="13" dependencies="" dependenciesKind=""/>
    <Output valueReference="14" dependencies="" dependenciesKind=""/>
    <Output valueReference="15" dependencies="" dependenciesKind=""/>
    <Output valueReference="16" dependencies="" dependenciesKind=""/>
    <Output valueReference="17" dependencies="" dependenciesKind=""/>
    <Output valueReference="18" dependencies="" dependenciesKind=""/>
    <Output valueReference="19" dependencies="" dependenciesKind=""/>
    <Output valueReference="20" dependencies="" dependenciesKind=""/>
    <Output valueReference="21" dependencies="" dependenciesKind=""/>
    <Output valueReference="22" dependencies="" dependenciesKind=""/>
    <Output valueReference="23" dependencies="" dependenciesKind=""/>
    <Output valueReference="24" dependencies="" dependenciesKind=""/>
    <Output valueReference="25" dependencies="" dependenciesKind=""/>
    <Output valueReference="26" dependencies="" dependenciesKind=""/>
    <Output valueReference="27" dependencies="" dependenciesKind=""/>
    <Output valueReference="28" dependencies="" dependenciesKind=""/>
    <Output valueReference="29" dependencies="" dependenciesKind=""/>
    <Output valueReference="30" dependencies="" dependenciesKind=""/>
    <Output valueReference="31" dependencies="" dependenciesKind=""/>
    <Output valueReference="32" dependencies="0" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="115" dependencies="11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="116" dependencies="11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="117" dependencies="11 12 13 14 15 16" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="118" dependencies="11 12 17 18 19" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="119" dependencies="11 12 17 18 19" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="120" dependencies="11 12 17 18 19" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="121" dependencies="11 12 13 14 15 16 17 18 19 0 1000000" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="122" dependencies="11 12 13 14 15 16 17 18 19 0 1000000" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="123" dependencies="11 12 13 14 15 16 17 18 19 0 1000000" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="124" dependencies="11 12 13 14 15 16 17 18 19 0 1000000" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="125" dependencies="11 12 13 14 15 16 17 18 19 0 1000000" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="126" dependencies="11 12 13 14 15 16 17 18 19 0 1000000" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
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
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
  </ModelStructure>
</fmiModelDescription>
