<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="RegionTrackingController" instantiationToken="{76ee3e35-e154-51a1-ac9f-1e6bce9c93f4}" description="Command-filter-based region-tracking control for the ODIN AUV (J. Mar. Sci. Eng. 2023), with comparison methods" author="odin-fmu" version="0.1.0" copyright="Copyright (c) 2026 the odin-fmu authors" license="MIT" generationTool="odin-fmu fmu-build" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="RegionTrackingController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/s2">
      <BaseUnit kg="1" m="1" s="-4"/>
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
    <Float64Type name="Float64_N_m" unit="N.m"/>
    <Float64Type name="Float64_N_s_per_m" unit="N.s/m"/>
    <Float64Type name="Float64_N_per_s2" unit="N/s2"/>
    <Float64Type name="Float64_N_s2_per_m2" unit="N.s2/m2"/>
    <Float64Type name="Float64_N_m_s" unit="N.m.s"/>
    <Float64Type name="Float64_N_m_s2" unit="N.m.s2"/>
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
    <Float64 name="eta_meas[1]" valueReference="0" description="Measured pose [x, y, z, phi, theta, psi] (m, rad)" causality="input" variability="continuous" declaredType="Float64_m" start="0"/>
    <Float64 name="eta_meas[2]" valueReference="1" description="Measured pose [x, y, z, phi, theta, psi] (m, rad)" causality="input" variability="continuous" declaredType="Float64_m" start="0"/>
    <Float64 name="eta_meas[3]" valueReference="2" description="Measured pose [x, y, z, phi, theta, psi] (m, rad)" causality="input" variability="continuous" declaredType="Float64_m" start="0"/>
    <Float64 name="eta_meas[4]" valueReference="3" description="Measured pose [x, y, z, phi, theta, psi] (m, rad)" causality="input" variability="continuous" declaredType="Float64_rad" start="0"/>
    <Float64 name="eta_meas[5]" valueReference="4" description="Measured pose [x, y, z, phi, theta, psi] (m, rad)" causality="input" variability="continuous" declaredType="Float64_rad" start="0"/>
    <Float64 name="eta_meas[6]" valueReference="5" description="Measured pose [x, y, z, phi, theta, psi] (m, rad)" causality="input" variability="continuous" declaredType="Float64_rad" start="0"/>
    <Float64 name="nu_meas[1]" valueReference="6" description="Measured body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="input" variability="continuous" declaredType="Float64_m_per_s" start="0"/>
    <Float64 name="nu_meas[2]" valueReference="7" description="Measured body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="input" variability="continuous" declaredType="Float64_m_per_s" start="0"/>
    <Float64 name="nu_meas[3]" valueReference="8" description="Measured body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="input" variability="continuous" declaredType="Float64_m_per_s" start="0"/>
    <Float64 name="nu_meas[4]" valueReference="9" description="Measured body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="input" variability="continuous" declaredType="Float64_rad_per_s" start="0"/>
    <Float64 name="nu_meas[5]" valueReference="10" description="Measured body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="input" variability="continuous" declaredType="Float64_rad_per_s" start="0"/>
    <Float64 name="nu_meas[6]" valueReference="11" description="Measured body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="input" variability="continuous" declaredType="Float64_rad_per_s" start="0"/>
    <Float64 name="u" valueReference="12" description="Thrust commands E+ tau_ac of T1..T8" causality="output" variability="continuous" declaredType="Float64_N">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="eta_d[1]" valueReference="20" description="Desired pose (paper Section 4.1 (6))" causality="output" variability="continuous" declaredType="Float64_m"/>
    <Float64 name="eta_d[2]" valueReference="21" description="Desired pose (paper Section 4.1 (6))" causality="output" variability="continuous" declaredType="Float64_m"/>
    <Float64 name="eta_d[3]" valueReference="22" description="Desired pose (paper Section 4.1 (6))" causality="output" variability="continuous" declaredType="Float64_m"/>
    <Float64 name="eta_d[4]" valueReference="23" description="Desired pose (paper Section 4.1 (6))" causality="output" variability="continuous" declaredType="Float64_rad"/>
    <Float64 name="eta_d[5]" valueReference="24" description="Desired pose (paper Section 4.1 (6))" causality="output" variability="continuous" declaredType="Float64_rad"/>
    <Float64 name="eta_d[6]" valueReference="25" description="Desired pose (paper Section 4.1 (6))" causality="output" variability="continuous" declaredType="Float64_rad"/>
    <Float64 name="e[1]" valueReference="26" description="Tracking error eta - eta_d (angles wrapped)" causality="output" variability="continuous" declaredType="Float64_m"/>
    <Float64 name="e[2]" valueReference="27" description="Tracking error eta - eta_d (angles wrapped)" causality="output" variability="continuous" declaredType="Float64_m"/>
    <Float64 name="e[3]" valueReference="28" description="Tracking error eta - eta_d (angles wrapped)" causality="output" variability="continuous" declaredType="Float64_m"/>
    <Float64 name="e[4]" valueReference="29" description="Tracking error eta - eta_d (angles wrapped)" causality="output" variability="continuous" declaredType="Float64_rad"/>
    <Float64 name="e[5]" valueReference="30" description="Tracking error eta - eta_d (angles wrapped)" causality="output" variability="continuous" declaredType="Float64_rad"/>
    <Float64 name="e[6]" valueReference="31" description="Tracking error eta - eta_d (angles wrapped)" causality="output" variability="continuous" declaredType="Float64_rad"/>
    <Float64 name="rho" valueReference="32" description="Funnel width rho(t), Eq. 3" causality="output" variability="continuous" declaredType="Float64_m"/>
    <Float64 name="sigma_r" valueReference="33" description="Transformed error, Eq. 8" causality="output" variability="continuous" declaredType="Float64_1">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="tau_c[1]" valueReference="39" description="Control law, Eq. 21 (N, N m)" causality="output" variability="continuous" declaredType="Float64_N"/>
    <Float64 name="tau_c[2]" valueReference="40" description="Control law, Eq. 21 (N, N m)" causality="output" variability="continuous" declaredType="Float64_N"/>
    <Float64 name="tau_c[3]" valueReference="41" description="Control law, Eq. 21 (N, N m)" causality="output" variability="continuous" declaredType="Float64_N"/>
    <Float64 name="tau_c[4]" valueReference="42" description="Control law, Eq. 21 (N, N m)" causality="output" variability="continuous" declaredType="Float64_N_m"/>
    <Float64 name="tau_c[5]" valueReference="43" description="Control law, Eq. 21 (N, N m)" causality="output" variability="continuous" declaredType="Float64_N_m"/>
    <Float64 name="tau_c[6]" valueReference="44" description="Control law, Eq. 21 (N, N m)" causality="output" variability="continuous" declaredType="Float64_N_m"/>
    <Float64 name="tau_ac[1]" valueReference="45" description="Filtered control, Eq. 20 (N, N m)" causality="output" variability="continuous" declaredType="Float64_N"/>
    <Float64 name="tau_ac[2]" valueReference="46" description="Filtered control, Eq. 20 (N, N m)" causality="output" variability="continuous" declaredType="Float64_N"/>
    <Float64 name="tau_ac[3]" valueReference="47" description="Filtered control, Eq. 20 (N, N m)" causality="output" variability="continuous" declaredType="Float64_N"/>
    <Float64 name="tau_ac[4]" valueReference="48" description="Filtered control, Eq. 20 (N, N m)" causality="output" variability="continuous" declaredType="Float64_N_m"/>
    <Float64 name="tau_ac[5]" valueReference="49" description="Filtered control, Eq. 20 (N, N m)" causality="output" variability="continuous" declaredType="Float64_N_m"/>
    <Float64 name="tau_ac[6]" valueReference="50" description="Filtered control, Eq. 20 (N, N m)" causality="output" variability="continuous" declaredType="Float64_N_m"/>
    <Float64 name="d_hat[1]" valueReference="51" description="Disturbance estimate (N, N m)" causality="output" variability="continuous" declaredType="Float64_N"/>
    <Float64 name="d_hat[2]" valueReference="52" description="Disturbance estimate (N, N m)" causality="output" variability="continuous" declaredType="Float64_N"/>
    <Float64 name="d_hat[3]" valueReference="53" description="Disturbance estimate (N, N m)" causality="output" variability="continuous" declaredType="Float64_N"/>
    <Float64 name="d_hat[4]" valueReference="54" description="Disturbance estimate (N, N m)" causality="output" variability="continuous" declaredType="Float64_N_m"/>
    <Float64 name="d_hat[5]" valueReference="55" description="Disturbance estimate (N, N m)" causality="output" variability="continuous" declaredType="Float64_N_m"/>
    <Float64 name="d_hat[6]" valueReference="56" description="Disturbance estimate (N, N m)" causality="output" variability="continuous" declaredType="Float64_N_m"/>
    <Boolean name="constraint_violated" valueReference="57" description="Latched: an error has left the funnel" causality="output" variability="discrete"/>
    <Float64 name="rho_init" valueReference="58" description="rho(0) of Eq. 3 (paper Case 1: 1 + rho_T); m for positions, rad for angles" causality="parameter" variability="fixed" declaredType="Float64_m" start="1.5" initial="exact"/>
    <Float64 name="rho_final" valueReference="59" description="rho_T of Eq. 3 (paper Case 1: 0.5)" causality="parameter" variability="fixed" declaredType="Float64_m" start="0.5" initial="exact"/>
    <Float64 name="t_converge" valueReference="60" description="T of Eq. 3 (paper: 40)" causality="parameter" variability="fixed" declaredType="Float64_s" start="40" initial="exact"/>
    <Float64 name="q1" valueReference="61" description="q1 of kappa = q1/q2, Eq. 3 (paper: 1)" causality="parameter" variability="fixed" declaredType="Float64_1" start="1" initial="exact"/>
    <Float64 name="q2" valueReference="62" description="q2 (paper: 2)" causality="parameter" variability="fixed" declaredType="Float64_1" start="2" initial="exact"/>
    <Float64 name="delta" valueReference="63" description="Overshoot parameter of Eq. 5 (substitute: 1, implied by the printed r1, r2)" causality="parameter" variability="fixed" declaredType="Float64_1" start="1" initial="exact"/>
    <Float64 name="theta_t" valueReference="64" description="Allowed error of Eq. 7 (paper Case 1: 0.2)" causality="parameter" variability="fixed" declaredType="Float64_1" start="0.2" initial="exact"/>
    <Float64 name="epsilon" valueReference="65" description="epsilon of Eq. 8 (paper Case 1: 0.2)" causality="parameter" variability="fixed" declaredType="Float64_1" start="0.2" initial="exact"/>
    <Float64 name="k1" valueReference="66" description="k1 of Eqs. 14, 15 (paper Case 1: 1.2)" causality="parameter" variability="fixed" declaredType="Float64_1_per_s" start="1.2" initial="exact"/>
    <Float64 name="k2" valueReference="67" description="k2 of Eqs. 21, 22 (paper Case 1: 3)" causality="parameter" variability="fixed" declaredType="Float64_1_per_s" start="3" initial="exact"/>
    <Float64 name="k_v" valueReference="68" description="k_v of Eq. 14 (paper: 1)" causality="parameter" variability="fixed" declaredType="Float64_1_per_s" start="1" initial="exact"/>
    <Float64 name="k_tau" valueReference="69" description="k_tau of Eq. 21 (paper: 1)" causality="parameter" variability="fixed" declaredType="Float64_1_per_s" start="1" initial="exact"/>
    <Float64 name="r3" valueReference="70" description="First command filter, Eq. 12 (paper: 5)" causality="parameter" variability="fixed" declaredType="Float64_1" start="5" initial="exact"/>
    <Float64 name="r4" valueReference="71" description="First command filter, Eq. 12 (paper: 10)" causality="parameter" variability="fixed" declaredType="Float64_1" start="10" initial="exact"/>
    <Float64 name="r5" valueReference="72" description="Second command filter, Eq. 20: working default 58.09 so that tau_ac can follow tau_c (see the README&apos;s gain study); paper: 1" causality="parameter" variability="fixed" declaredType="Float64_1" start="58.09" initial="exact"/>
    <Float64 name="r6" valueReference="73" description="Second command filter, Eq. 20 (paper: 10)" causality="parameter" variability="fixed" declaredType="Float64_N_per_s2" start="10" initial="exact"/>
    <Float64 name="a1" valueReference="74" description="Compensator A gain, Eq. 15 (substitute: 1)" causality="parameter" variability="fixed" declaredType="Float64_1_per_s" start="1" initial="exact"/>
    <Float64 name="b1" valueReference="75" description="Compensator B gain, Eq. 22 (substitute: 1)" causality="parameter" variability="fixed" declaredType="Float64_1_per_s" start="1" initial="exact"/>
    <Float64 name="P" valueReference="76" description="Exponent P of zeta, Eq. 14 (paper: 1/3)" causality="parameter" variability="fixed" declaredType="Float64_1" start="0.3333333333333333" initial="exact"/>
    <Float64 name="omega" valueReference="77" description="omega of zeta, Eq. 14 (paper: 0.1)" causality="parameter" variability="fixed" declaredType="Float64_1" start="0.1" initial="exact"/>
    <Float64 name="observer_L" valueReference="78" description="Gain L of the disturbance observer (substitute for ref. 48)" causality="parameter" variability="fixed" declaredType="Float64_1" start="2" initial="exact"/>
    <Float64 name="epsilon_r" valueReference="79" description="Regularisation of 1/r2 (not in the paper)" causality="parameter" variability="fixed" declaredType="Float64_1" start="0.01" initial="exact"/>
    <Float64 name="inner_step" valueReference="80" description="Fixed inner integration step (interpretation: 1 ms)" causality="parameter" variability="fixed" declaredType="Float64_s" start="0.001" initial="exact"/>
    <Boolean name="filter1_enabled" valueReference="81" description="First command filter on (Eq. 12)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="filter2_enabled" valueReference="82" description="Second command filter on (Eq. 20)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="compensators_enabled" valueReference="83" description="Compensators A and B on (Eqs. 15, 22)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="observer_enabled" valueReference="84" description="Disturbance observer on" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="filter2_magnitude_limit" valueReference="85" description="Second filter tracks the achievable part of tau_c, direction kept per thruster group (Farrell et al. 2009; not in the paper; default off)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="thrust_feedback" valueReference="86" description="Observer and compensator B fed the thrust saturation lets through, from the paper&apos;s limits (not in the paper; default off)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="feedback_dead_zone" valueReference="87" description="With thrust_feedback: the thrust model includes the dead zone too (default off)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Int32 name="method" valueReference="88" description="1 proposed; 2 R28, 3 R31 (comparison methods reconstructed from the paper&apos;s description: dead-band artanh error with adaptive backstepping, unfiltered; shrinking transformation with a barrier Lyapunov function, unfiltered); 4 proposed without command filters" causality="parameter" variability="fixed" start="1" initial="exact" min="1" max="4"/>
    <Float64 name="adapt_omega" valueReference="89" description="R28 only: natural frequency of the adaptation loop, adaptation gain gamma = adapt_omega^2 (default k2/2, critically damped: 1.5 in Case 1, 2.5 in Case 2)" causality="parameter" variability="fixed" declaredType="Float64_1_per_s" start="1.5" initial="exact"/>
    <Float64 name="adapt_sigma" valueReference="90" description="R28 only: sigma-modification of the adaptive law (default 0.01)" causality="parameter" variability="fixed" declaredType="Float64_s" start="0.01" initial="exact"/>
    <Int32 name="reference" valueReference="91" description="1 the paper&apos;s trajectory (Section 4.1 (6)); 2 the inputs eta_d_in, eta_d_dot_in, eta_d_ddot_in, held over the communication step by a first-order hold" causality="parameter" variability="fixed" start="1" initial="exact" min="1" max="2"/>
    <Int32 name="observer_form" valueReference="92" description="Disturbance observer (substitutes for ref. 48): 0 Levant&apos;s differentiator (default); 1 first-order filter of the model residual (Chen et al. 2000); 2 fixed-time uniform robust exact differentiator (Cruz-Zavala et al. 2011); 3 sliding-mode observer with a filtered equivalent injection (Utkin et al. 1999)" causality="parameter" variability="fixed" start="0" initial="exact" min="0" max="3"/>
    <Float64 name="observer_K" valueReference="93" description="Observer forms 1 and 3: bandwidth of the residual&apos;s filter (default 2)" causality="parameter" variability="fixed" declaredType="Float64_1_per_s" start="2" initial="exact"/>
    <Float64 name="observer_mu" valueReference="94" description="Observer form 2: gain of the degree-3/2 terms, s/m on the translational axes and s/rad on the rotational (default 1)" causality="parameter" variability="fixed" declaredType="Float64_1" start="1" initial="exact"/>
    <Float64 name="observer_ks" valueReference="95" description="Observer form 3: sign gain, m/s2 on the translational axes and rad/s2 on the rotational, above the largest |M^-1 d| (default 5)" causality="parameter" variability="fixed" declaredType="Float64_1" start="5" initial="exact"/>
    <Float64 name="eta_d_in[1]" valueReference="96" description="Reference pose from a guidance block, used with reference = 2 (m, rad)" causality="input" variability="continuous" declaredType="Float64_m" start="0"/>
    <Float64 name="eta_d_in[2]" valueReference="97" description="Reference pose from a guidance block, used with reference = 2 (m, rad)" causality="input" variability="continuous" declaredType="Float64_m" start="0"/>
    <Float64 name="eta_d_in[3]" valueReference="98" description="Reference pose from a guidance block, used with reference = 2 (m, rad)" causality="input" variability="continuous" declaredType="Float64_m" start="0"/>
    <Float64 name="eta_d_in[4]" valueReference="99" description="Reference pose from a guidance block, used with reference = 2 (m, rad)" causality="input" variability="continuous" declaredType="Float64_rad" start="0"/>
    <Float64 name="eta_d_in[5]" valueReference="100" description="Reference pose from a guidance block, used with reference = 2 (m, rad)" causality="input" variability="continuous" declaredType="Float64_rad" start="0"/>
    <Float64 name="eta_d_in[6]" valueReference="101" description="Reference pose from a guidance block, used with reference = 2 (m, rad)" causality="input" variability="continuous" declaredType="Float64_rad" start="0"/>
    <Float64 name="eta_d_dot_in[1]" valueReference="102" description="Its time derivative (m/s, rad/s), reference = 2" causality="input" variability="continuous" declaredType="Float64_m_per_s" start="0"/>
    <Float64 name="eta_d_dot_in[2]" valueReference="103" description="Its time derivative (m/s, rad/s), reference = 2" causality="input" variability="continuous" declaredType="Float64_m_per_s" start="0"/>
    <Float64 name="eta_d_dot_in[3]" valueReference="104" description="Its time derivative (m/s, rad/s), reference = 2" causality="input" variability="continuous" declaredType="Float64_m_per_s" start="0"/>
    <Float64 name="eta_d_dot_in[4]" valueReference="105" description="Its time derivative (m/s, rad/s), reference = 2" causality="input" variability="continuous" declaredType="Float64_rad_per_s" start="0"/>
    <Float64 name="eta_d_dot_in[5]" valueReference="106" description="Its time derivative (m/s, rad/s), reference = 2" causality="input" variability="continuous" declaredType="Float64_rad_per_s" start="0"/>
    <Float64 name="eta_d_dot_in[6]" valueReference="107" description="Its time derivative (m/s, rad/s), reference = 2" causality="input" variability="continuous" declaredType="Float64_rad_per_s" start="0"/>
    <Float64 name="eta_d_ddot_in[1]" valueReference="108" description="Its second time derivative (m/s2, rad/s2), reference = 2" causality="input" variability="continuous" declaredType="Float64_m_per_s2" start="0"/>
    <Float64 name="eta_d_ddot_in[2]" valueReference="109" description="Its second time derivative (m/s2, rad/s2), reference = 2" causality="input" variability="continuous" declaredType="Float64_m_per_s2" start="0"/>
    <Float64 name="eta_d_ddot_in[3]" valueReference="110" description="Its second time derivative (m/s2, rad/s2), reference = 2" causality="input" variability="continuous" declaredType="Float64_m_per_s2" start="0"/>
    <Float64 name="eta_d_ddot_in[4]" valueReference="111" description="Its second time derivative (m/s2, rad/s2), reference = 2" causality="input" variability="continuous" declaredType="Float64_rad_per_s2" start="0"/>
    <Float64 name="eta_d_ddot_in[5]" valueReference="112" description="Its second time derivative (m/s2, rad/s2), reference = 2" causality="input" variability="continuous" declaredType="Float64_rad_per_s2" start="0"/>
    <Float64 name="eta_d_ddot_in[6]" valueReference="113" description="Its second time derivative (m/s2, rad/s2), reference = 2" causality="input" variability="continuous" declaredType="Float64_rad_per_s2" start="0"/>
    <Float64 name="m" valueReference="114" description="Mass (S1 substitute: often quoted ODIN mass)" causality="parameter" variability="fixed" declaredType="Float64_kg" start="125" initial="exact"/>
    <Float64 name="g" valueReference="115" description="Gravity" causality="parameter" variability="fixed" declaredType="Float64_m_per_s2" start="9.81" initial="exact"/>
    <Float64 name="B" valueReference="116" description="Buoyancy (S1: neutral, = m g)" causality="parameter" variability="fixed" declaredType="Float64_N" start="1226.25" initial="exact"/>
    <Float64 name="x_g" valueReference="117" description="Centre of gravity x in body frame (S1)" causality="parameter" variability="fixed" declaredType="Float64_m" start="0" initial="exact"/>
    <Float64 name="y_g" valueReference="118" description="Centre of gravity y (S1)" causality="parameter" variability="fixed" declaredType="Float64_m" start="0" initial="exact"/>
    <Float64 name="z_g" valueReference="119" description="Centre of gravity z (S1: bottom-heavy)" causality="parameter" variability="fixed" declaredType="Float64_m" start="0.05" initial="exact"/>
    <Float64 name="x_b" valueReference="120" description="Centre of buoyancy x (S1: origin at CB)" causality="parameter" variability="fixed" declaredType="Float64_m" start="0" initial="exact"/>
    <Float64 name="y_b" valueReference="121" description="Centre of buoyancy y (S1)" causality="parameter" variability="fixed" declaredType="Float64_m" start="0" initial="exact"/>
    <Float64 name="z_b" valueReference="122" description="Centre of buoyancy z (S1)" causality="parameter" variability="fixed" declaredType="Float64_m" start="0" initial="exact"/>
    <Float64 name="I_x" valueReference="123" description="Moment of inertia about CG (S1: between solid sphere and shell)" causality="parameter" variability="fixed" declaredType="Float64_kg_m2" start="5" initial="exact"/>
    <Float64 name="I_y" valueReference="124" description="Moment of inertia about CG (S1)" causality="parameter" variability="fixed" declaredType="Float64_kg_m2" start="5" initial="exact"/>
    <Float64 name="I_z" valueReference="125" description="Moment of inertia about CG (S1)" causality="parameter" variability="fixed" declaredType="Float64_kg_m2" start="5" initial="exact"/>
    <Float64 name="X_udot" valueReference="126" description="Added mass (S1: sphere, half the displaced mass)" causality="parameter" variability="fixed" declaredType="Float64_kg" start="-62.5" initial="exact"/>
    <Float64 name="Y_vdot" valueReference="127" description="Added mass (S1)" causality="parameter" variability="fixed" declaredType="Float64_kg" start="-62.5" initial="exact"/>
    <Float64 name="Z_wdot" valueReference="128" description="Added mass (S1)" causality="parameter" variability="fixed" declaredType="Float64_kg" start="-62.5" initial="exact"/>
    <Float64 name="K_pdot" valueReference="129" description="Added inertia (S1: ideal sphere, 0)" causality="parameter" variability="fixed" declaredType="Float64_kg_m2" start="0" initial="exact"/>
    <Float64 name="M_qdot" valueReference="130" description="Added inertia (S1)" causality="parameter" variability="fixed" declaredType="Float64_kg_m2" start="0" initial="exact"/>
    <Float64 name="N_rdot" valueReference="131" description="Added inertia (S1)" causality="parameter" variability="fixed" declaredType="Float64_kg_m2" start="0" initial="exact"/>
    <Float64 name="X_u" valueReference="132" description="Linear damping (S1: appendages, ducts)" causality="parameter" variability="fixed" declaredType="Float64_N_s_per_m" start="-20" initial="exact"/>
    <Float64 name="Y_v" valueReference="133" description="Linear damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_s_per_m" start="-20" initial="exact"/>
    <Float64 name="Z_w" valueReference="134" description="Linear damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_s_per_m" start="-20" initial="exact"/>
    <Float64 name="K_p" valueReference="135" description="Linear damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_m_s" start="-5" initial="exact"/>
    <Float64 name="M_q" valueReference="136" description="Linear damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_m_s" start="-5" initial="exact"/>
    <Float64 name="N_r" valueReference="137" description="Linear damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_m_s" start="-5" initial="exact"/>
    <Float64 name="X_uu" valueReference="138" description="Quadratic damping (S1: 0.5 rho C_D A, C_D = 1, r = 0.3076 m)" causality="parameter" variability="fixed" declaredType="Float64_N_s2_per_m2" start="-152" initial="exact"/>
    <Float64 name="Y_vv" valueReference="139" description="Quadratic damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_s2_per_m2" start="-152" initial="exact"/>
    <Float64 name="Z_ww" valueReference="140" description="Quadratic damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_s2_per_m2" start="-152" initial="exact"/>
    <Float64 name="K_pp" valueReference="141" description="Quadratic damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_m_s2" start="-20" initial="exact"/>
    <Float64 name="M_qq" valueReference="142" description="Quadratic damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_m_s2" start="-20" initial="exact"/>
    <Float64 name="N_rr" valueReference="143" description="Quadratic damping (S1)" causality="parameter" variability="fixed" declaredType="Float64_N_m_s2" start="-20" initial="exact"/>
    <Float64 name="R" valueReference="144" description="Horizontal thruster lever (paper Section 4.1)" causality="parameter" variability="fixed" declaredType="Float64_m" start="0.381" initial="exact"/>
    <Float64 name="R_z" valueReference="145" description="Yaw lever of the horizontal thrusters (paper Section 4.1)" causality="parameter" variability="fixed" declaredType="Float64_m" start="0.508" initial="exact"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="12"/>
    <Output valueReference="20"/>
    <Output valueReference="21"/>
    <Output valueReference="22"/>
    <Output valueReference="23"/>
    <Output valueReference="24"/>
    <Output valueReference="25"/>
    <Output valueReference="26"/>
    <Output valueReference="27"/>
    <Output valueReference="28"/>
    <Output valueReference="29"/>
    <Output valueReference="30"/>
    <Output valueReference="31"/>
    <Output valueReference="32"/>
    <Output valueReference="33"/>
    <Output valueReference="39"/>
    <Output valueReference="40"/>
    <Output valueReference="41"/>
    <Output valueReference="42"/>
    <Output valueReference="43"/>
    <Output valueReference="44"/>
    <Output valueReference="45"/>
    <Output valueReference="46"/>
    <Output valueReference="47"/>
    <Output valueReference="48"/>
    <Output valueReference="49"/>
    <Output valueReference="50"/>
    <Output valueReference="51"/>
    <Output valueReference="52"/>
    <Output valueReference="53"/>
    <Output valueReference="54"/>
    <Output valueReference="55"/>
    <Output valueReference="56"/>
    <Output valueReference="57"/>
    <InitialUnknown valueReference="12"/>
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
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="45"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
  </ModelStructure>
</fmiModelDescription>
