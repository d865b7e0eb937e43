<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RegionTrackingController" guid="{76ee3e35-e154-51a1-ac9f-1e6bce9c93f4}" description="Command-filter-based region-tracking control for the ODIN AUV (J. Mar. Sci. Eng. 2023), with comparison methods" author="odin-fmu" version="0.1.0" copyright="Copyright (c) 2026 the odin-fmu authors" license="MIT" generationTool="odin-fmu fmu-build" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="RegionTrackingController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="eta_meas[1]" valueReference="0" description="Measured pose [x, y, z, phi, theta, psi] (m, rad)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="eta_meas[2]" valueReference="1" description="Measured pose [x, y, z, phi, theta, psi] (m, rad)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="eta_meas[3]" valueReference="2" description="Measured pose [x, y, z, phi, theta, psi] (m, rad)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="eta_meas[4]" valueReference="3" description="Measured pose [x, y, z, phi, theta, psi] (m, rad)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="eta_meas[5]" valueReference="4" description="Measured pose [x, y, z, phi, theta, psi] (m, rad)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="eta_meas[6]" valueReference="5" description="Measured pose [x, y, z, phi, theta, psi] (m, rad)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="nu_meas[1]" valueReference="6" description="Measured body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="nu_meas[2]" valueReference="7" description="Measured body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="nu_meas[3]" valueReference="8" description="Measured body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="nu_meas[4]" valueReference="9" description="Measured body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="nu_meas[5]" valueReference="10" description="Measured body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="nu_meas[6]" valueReference="11" description="Measured body velocity [u, v, w, p, q, r] (m/s, rad/s)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="u[1]" valueReference="12" description="Thrust commands E+ tau_ac of T1..T8" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="u[2]" valueReference="13" description="Thrust commands E+ tau_ac of T1..T8" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="u[3]" valueReference="14" description="Thrust commands E+ tau_ac of T1..T8" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="u[4]" valueReference="15" description="Thrust commands E+ tau_ac of T1..T8" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="u[5]" valueReference="16" description="Thrust commands E+ tau_ac of T1..T8" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="u[6]" valueReference="17" description="Thrust commands E+ tau_ac of T1..T8" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="u[7]" valueReference="18" description="Thrust commands E+ tau_ac of T1..T8" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="u[8]" valueReference="19" description="Thrust commands E+ tau_ac of T1..T8" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="eta_d[1]" valueReference="20" description="Desired pose (paper Section 4.1 (6))" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="eta_d[2]" valueReference="21" description="Desired pose (paper Section 4.1 (6))" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="eta_d[3]" valueReference="22" description="Desired pose (paper Section 4.1 (6))" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="eta_d[4]" valueReference="23" description="Desired pose (paper Section 4.1 (6))" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="eta_d[5]" valueReference="24" description="Desired pose (paper Section 4.1 (6))" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="eta_d[6]" valueReference="25" description="Desired pose (paper Section 4.1 (6))" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="e[1]" valueReference="26" description="Tracking error eta - eta_d (angles wrapped)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="e[2]" valueReference="27" description="Tracking error eta - eta_d (angles wrapped)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="e[3]" valueReference="28" description="Tracking error eta - eta_d (angles wrapped)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="e[4]" valueReference="29" description="Tracking error eta - eta_d (angles wrapped)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="e[5]" valueReference="30" description="Tracking error eta - eta_d (angles wrapped)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="e[6]" valueReference="31" description="Tracking error eta - eta_d (angles wrapped)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="rho" valueReference="32" description="Funnel width rho(t), Eq. 3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="sigma_r[1]" valueReference="33" description="Transformed error, Eq. 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="sigma_r[2]" valueReference="34" description="Transformed error, Eq. 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="sigma_r[3]" valueReference="35" description="Transformed error, Eq. 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="sigma_r[4]" valueReference="36" description="Transformed error, Eq. 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="sigma_r[5]" valueReference="37" description="Transformed error, Eq. 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="sigma_r[6]" valueReference="38" description="Transformed error, Eq. 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="tau_c[1]" valueReference="39" description="Control law, Eq. 21 (N, N m)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="tau_c[2]" valueReference="40" description="Control law, Eq. 21 (N, N m)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="tau_c[3]" valueReference="41" description="Control law, Eq. 21 (N, N m)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="tau_c[4]" valueReference="42" description="Control law, Eq. 21 (N, N m)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="tau_c[5]" valueReference="43" description="Control law, Eq. 21 (N, N m)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="tau_c[6]" valueReference="44" description="Control law, Eq. 21 (N, N m)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="tau_ac[1]" valueReference="45" description="Filtered control, Eq. 20 (N, N m)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="tau_ac[2]" valueReference="46" description="Filtered control, Eq. 20 (N, N m)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="tau_ac[3]" valueReference="47" description="Filtered control, Eq. 20 (N, N m)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="tau_ac[4]" valueReference="48" description="Filtered control, Eq. 20 (N, N m)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="tau_ac[5]" valueReference="49" description="Filtered control, Eq. 20 (N, N m)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="tau_ac[6]" valueReference="50" description="Filtered control, Eq. 20 (N, N m)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="d_hat[1]" valueReference="51" description="Disturbance estimate (N, N m)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="d_hat[2]" valueReference="52" description="Disturbance estimate (N, N m)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="d_hat[3]" valueReference="53" description="Disturbance estimate (N, N m)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="d_hat[4]" valueReference="54" description="Disturbance estimate (N, N m)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="d_hat[5]" valueReference="55" description="Disturbance estimate (N, N m)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="d_hat[6]" valueReference="56" description="Disturbance estimate (N, N m)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="constraint_violated" valueReference="57" description="Latched: an error has left the funnel" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="rho_init" valueReference="58" description="rho(0) of Eq. 3 (paper Case 1: 1 + rho_T); m for positions, rad for angles" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="rho_final" valueReference="59" description="rho_T of Eq. 3 (paper Case 1: 0.5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="t_converge" valueReference="60" description="T of Eq. 3 (paper: 40)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="40.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="q1" valueReference="61" description="q1 of kappa = q1/q2, Eq. 3 (paper: 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="q2" valueReference="62" description="q2 (paper: 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="delta" valueReference="63" description="Overshoot parameter of Eq. 5 (substitute: 1, implied by the printed r1, r2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="theta_t" valueReference="64" description="Allowed error of Eq. 7 (paper Case 1: 0.2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.2"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="epsilon" valueReference="65" description="epsilon of Eq. 8 (paper Case 1: 0.2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.2"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="k1" valueReference="66" description="k1 of Eqs. 14, 15 (paper Case 1: 1.2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1.2"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="k2" valueReference="67" description="k2 of Eqs. 21, 22 (paper Case 1: 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="3.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="k_v" valueReference="68" description="k_v of Eq. 14 (paper: 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="k_tau" valueReference="69" description="k_tau of Eq. 21 (paper: 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="r3" valueReference="70" description="First command filter, Eq. 12 (paper: 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="5.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="r4" valueReference="71" description="First command filter, Eq. 12 (paper: 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="10.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="r5" valueReference="72" description="Second command filter, Eq. 20: working default 58.09 so that tau_ac can follow tau_c (see the README's gain study); paper: 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="58.09"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="r6" valueReference="73" description="Second command filter, Eq. 20 (paper: 10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/s2" start="10.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="a1" valueReference="74" description="Compensator A gain, Eq. 15 (substitute: 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="b1" valueReference="75" description="Compensator B gain, Eq. 22 (substitute: 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="P" valueReference="76" description="Exponent P of zeta, Eq. 14 (paper: 1/3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.3333333333333333"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="omega" valueReference="77" description="omega of zeta, Eq. 14 (paper: 0.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.1"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="observer_L" valueReference="78" description="Gain L of the disturbance observer (substitute for ref. 48)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="epsilon_r" valueReference="79" description="Regularisation of 1/r2 (not in the paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.01"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="inner_step" valueReference="80" description="Fixed inner integration step (interpretation: 1 ms)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="filter1_enabled" valueReference="81" description="First command filter on (Eq. 12)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="filter2_enabled" valueReference="82" description="Second command filter on (Eq. 20)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="compensators_enabled" valueReference="83" description="Compensators A and B on (Eqs. 15, 22)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="observer_enabled" valueReference="84" description="Disturbance observer on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="filter2_magnitude_limit" valueReference="85" description="Second filter tracks the achievable part of tau_c, direction kept per thruster group (Farrell et al. 2009; not in the paper; default off)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="thrust_feedback" valueReference="86" description="Observer and compensator B fed the thrust saturation lets through, from the paper's limits (not in the paper; default off)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="feedback_dead_zone" valueReference="87" description="With thrust_feedback: the thrust model includes the dead zone too (default off)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="method" valueReference="88" description="1 proposed; 2 R28, 3 R31 (comparison methods reconstructed from the paper's description: dead-band artanh error with adaptive backstepping, unfiltered; shrinking transformation with a barrier Lyapunov function, unfiltered); 4 proposed without command filters" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="adapt_omega" valueReference="89" description="R28 only: natural frequency of the adaptation loop, adaptation gain gamma = adapt_omega^2 (default k2/2, critically damped: 1.5 in Case 1, 2.5 in Case 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1.5"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="adapt_sigma" valueReference="90" description="R28 only: sigma-modification of the adaptive law (default 0.01)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.01"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="reference" valueReference="91" description="1 the paper's trajectory (Section 4.1 (6)); 2 the inputs eta_d_in, eta_d_dot_in, eta_d_ddot_in, held over the communication step by a first-order hold" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="observer_form" valueReference="92" description="Disturbance observer (substitutes for ref. 48): 0 Levant's differentiator (default); 1 first-order filter of the model residual (Chen et al. 2000); 2 fixed-time uniform robust exact differentiator (Cruz-Zavala et al. 2011); 3 sliding-mode observer with a filtered equivalent injection (Utkin et al. 1999)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="observer_K" valueReference="93" description="Observer forms 1 and 3: bandwidth of the residual's filter (default 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="2.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="observer_mu" valueReference="94" description="Observer form 2: gain of the degree-3/2 terms, s/m on the translational axes and s/rad on the rotational (default 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="observer_ks" valueReference="95" description="Observer form 3: sign gain, m/s2 on the translational axes and rad/s2 on the rotational, above the largest |M^-1 d| (default 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="5.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="eta_d_in[1]" valueReference="96" description="Reference pose from a guidance block, used with reference = 2 (m, rad)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="eta_d_in[2]" valueReference="97" description="Reference pose from a guidance block, used with reference = 2 (m, rad)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="eta_d_in[3]" valueReference="98" description="Reference pose from a guidance block, used with reference = 2 (m, rad)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="eta_d_in[4]" valueReference="99" description="Reference pose from a guidance block, used with reference = 2 (m, rad)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="eta_d_in[5]" valueReference="100" description="Reference pose from a guidance block, used with reference = 2 (m, rad)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="eta_d_in[6]" valueReference="101" description="Reference pose from a guidance block, used with reference = 2 (m, rad)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="eta_d_dot_in[1]" valueReference="102" description="Its time derivative (m/s, rad/s), reference = 2" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="eta_d_dot_in[2]" valueReference="103" description="Its time derivative (m/s, rad/s), reference = 2" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="eta_d_dot_in[3]" valueReference="104" description="Its time derivative (m/s, rad/s), reference = 2" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="eta_d_dot_in[4]" valueReference="105" description="Its time derivative (m/s, rad/s), reference = 2" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="eta_d_dot_in[5]" valueReference="106" description="Its time derivative (m/s, rad/s), reference = 2" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="eta_d_dot_in[6]" valueReference="107" description="Its time derivative (m/s, rad/s), reference = 2" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="eta_d_ddot_in[1]" valueReference="108" description="Its second time derivative (m/s2, rad/s2), reference = 2" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="eta_d_ddot_in[2]" valueReference="109" description="Its second time derivative (m/s2, rad/s2), reference = 2" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="eta_d_ddot_in[3]" valueReference="110" description="Its second time derivative (m/s2, rad/s2), reference = 2" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="eta_d_ddot_in[4]" valueReference="111" description="Its second time derivative (m/s2, rad/s2), reference = 2" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="eta_d_ddot_in[5]" valueReference="112" description="Its second time derivative (m/s2, rad/s2), reference = 2" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="eta_d_ddot_in[6]" valueReference="113" description="Its second time derivative (m/s2, rad/s2), reference = 2" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="m" valueReference="114" description="Mass (S1 substitute: often quoted ODIN mass)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="125.0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="g" valueReference="115" description="Gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="B" valueReference="116" description="Buoyancy (S1: neutral, = m g)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="1226.25"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="x_g" valueReference="117" description="Centre of gravity x in body frame (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="y_g" valueReference="118" description="Centre of gravity y (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="z_g" valueReference="119" description="Centre of gravity z (S1: bottom-heavy)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="x_b" valueReference="120" description="Centre of buoyancy x (S1: origin at CB)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="y_b" valueReference="121" description="Centre of buoyancy y (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="z_b" valueReference="122" description="Centre of buoyancy z (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="I_x" valueReference="123" description="Moment of inertia about CG (S1: between solid sphere and shell)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="5.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="I_y" valueReference="124" description="Moment of inertia about CG (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="5.0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="I_z" valueReference="125" description="Moment of inertia about CG (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="5.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="X_udot" valueReference="126" description="Added mass (S1: sphere, half the displaced mass)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="-62.5"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="Y_vdot" valueReference="127" description="Added mass (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="-62.5"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="Z_wdot" valueReference="128" description="Added mass (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="-62.5"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="K_pdot" valueReference="129" description="Added inertia (S1: ideal sphere, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="M_qdot" valueReference="130" description="Added inertia (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="N_rdot" valueReference="131" description="Added inertia (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="X_u" valueReference="132" description="Linear damping (S1: appendages, ducts)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="-20.0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="Y_v" valueReference="133" description="Linear damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="-20.0"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="Z_w" valueReference="134" description="Linear damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="-20.0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="K_p" valueReference="135" description="Linear damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="-5.0"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="M_q" valueReference="136" description="Linear damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="-5.0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="N_r" valueReference="137" description="Linear damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="-5.0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="X_uu" valueReference="138" description="Quadratic damping (S1: 0.5 rho C_D A, C_D = 1, r = 0.3076 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" start="-152.0"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="Y_vv" valueReference="139" description="Quadratic damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" start="-152.0"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="Z_ww" valueReference="140" description="Quadratic damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" start="-152.0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="K_pp" valueReference="141" description="Quadratic damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2" start="-20.0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="M_qq" valueReference="142" description="Quadratic damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2" start="-20.0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="N_rr" valueReference="143" description="Quadratic damping (S1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2" start="-20.0"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="R" valueReference="144" description="Horizontal thruster lever (paper Section 4.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.381"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="R_z" valueReference="145" description="Yaw lever of the horizontal thrusters (paper Section 4.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.508"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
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
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
