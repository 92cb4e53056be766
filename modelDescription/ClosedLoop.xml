<?xml version="1.0" encoding="UTF-8"?>
<!-- Composed by the packager (fmu-package compose) from ClosedLoop.toml and the components' descriptions. Do not edit. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="ClosedLoop"
  guid="{4e9e45d7-e235-d703-9a48-5094bf3ba5c8}"
  description="SwitchedManipulator and SmcDoController in one FMU, coupled Gauss-Seidel at every internal step: the paper's closed loop (defaults: with observer, periodic switching tau_D = 2 s)"
  author="smc-fmu contributors"
  version="0.1.0"
  generationTool="smc-fmu fmu-package compose"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="ClosedLoop"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="rad/s2"><BaseUnit rad="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="rad/(N.m.s2)"><BaseUnit rad="1" kg="-1" m="-2"/></Unit>
    <Unit name="1/s2"><BaseUnit s="-2"/></Unit>
    <Unit name="N.m/s"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="rad/s3"><BaseUnit rad="1" s="-3"/></Unit>
    <Unit name="rad^0.5/s^1.5"/>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="SwitchingLaw" description="How the active mode sigma(t) is chosen">
      <Enumeration>
        <Item name="periodic" value="1" description="Alternate between mode 1 and 2 every tau_D seconds"/>
        <Item name="random" value="2" description="Random switching with average dwell time tau_a and chatter bound N0, reproducible from seed"/>
        <Item name="external" value="3" description="The mode is the input mode_in, held over each communication step"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ReachingLaw" description="The reaching term R(s) of u = (c e' + r'' + b_i theta' + f_hat + R(s)) / a_i">
      <Enumeration>
        <Item name="sign" value="1" description="k_f sgn(s), the paper's"/>
        <Item name="saturation" value="2" description="k_f sat(s / phi), sat(x) = min(1, max(-1, x)): a boundary layer against chattering"/>
        <Item name="tanh" value="3" description="k_f tanh(s / phi)"/>
        <Item name="exponential" value="4" description="k_f sgn(s) + q s"/>
        <Item name="super_twisting" value="5" description="st_alpha sqrt(|s|) sgn(s) + v, v_(k+1) = v_k + h st_beta sgn(s_k), v_0 = 0"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ObserverInit" description="Where the observer's x_hat starts">
      <Enumeration>
        <Item name="zero" value="1" description="At x_hat_start (the paper's, with x_hat_start = 0)"/>
        <Item name="measured" value="2" description="At the measured e'(t0) of the first step, so that f_hat does not peak at start-up"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ObserverMode" description="One observer, or one per mode">
      <Enumeration>
        <Item name="single" value="1" description="One observer using the active mode's nominal a_i, b_i (the paper's)"/>
        <Item name="per_mode" value="2" description="One estimate per mode: only the active mode's observer runs, the others hold their f_hat; x_hat carries over a switch"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Switching instants and lifecycle events"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors: refused calls and failed steps (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.001"/>

  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="fixed_step" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="Longest internal step (fixed_step &gt; 0): a communication step h is done in ceil(h / fixed_step) equal steps, each a Gauss-Seidel exchange followed by a step of both components">
      <Real unit="s" start="0.001"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="plant.mode_in" valueReference="2" causality="input" variability="discrete" description="Commanded mode (1 or 2), used only when switching_law = external">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="plant.theta" valueReference="3" causality="output" variability="continuous" initial="calculated" description="Joint angle">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="plant.omega" valueReference="4" causality="output" variability="continuous" initial="calculated" description="Joint angular velocity theta'">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="plant.sigma" valueReference="5" causality="output" variability="discrete" initial="calculated" description="Active mode (1 or 2)">
      <Integer min="1" max="2"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="plant.f" valueReference="6" causality="output" variability="continuous" initial="calculated" description="Lumped disturbance of the active mode, f_i(t) = f_offset_i + f_amplitude_i sin(f_frequency t)">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="plant.a1" valueReference="7" causality="parameter" variability="fixed" initial="exact" description="Input gain a = 1/I of mode 1 (a &gt; 0)">
      <Real unit="rad/(N.m.s2)" start="6"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="plant.a2" valueReference="8" causality="parameter" variability="fixed" initial="exact" description="Input gain a = 1/I of mode 2 (a &gt; 0)">
      <Real unit="rad/(N.m.s2)" start="8"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="plant.b1" valueReference="9" causality="parameter" variability="fixed" initial="exact" description="Viscous damping b = d/I of mode 1 (b &gt;= 0)">
      <Real unit="1/s" start="12" min="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="plant.b2" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="Viscous damping b = d/I of mode 2 (b &gt;= 0)">
      <Real unit="1/s" start="15" min="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="plant.f_offset1" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="Constant part of the disturbance of mode 1">
      <Real unit="rad/s2" start="3"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="plant.f_offset2" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="Constant part of the disturbance of mode 2">
      <Real unit="rad/s2" start="2"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="plant.f_amplitude1" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the sinusoidal part of the disturbance of mode 1">
      <Real unit="rad/s2" start="0.3"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="plant.f_amplitude2" valueReference="14" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the sinusoidal part of the disturbance of mode 2">
      <Real unit="rad/s2" start="0.2"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="plant.f_frequency" valueReference="15" causality="parameter" variability="fixed" initial="exact" description="Angular frequency of the sinusoidal part of the disturbance (both modes)">
      <Real unit="rad/s" start="1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="plant.theta_start" valueReference="16" causality="parameter" variability="fixed" initial="exact" description="Initial joint angle">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="plant.omega_start" valueReference="17" causality="parameter" variability="fixed" initial="exact" description="Initial joint angular velocity">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="plant.mode_start" valueReference="18" causality="parameter" variability="fixed" initial="exact" description="Mode active at the start time (periodic and random laws)">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="plant.switching_law" valueReference="19" causality="parameter" variability="fixed" initial="exact" description="How sigma(t) is chosen: periodic, random or external">
      <Enumeration declaredType="SwitchingLaw" start="1"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="plant.tau_D" valueReference="20" causality="parameter" variability="fixed" initial="exact" description="Dwell time of the periodic law (tau_D &gt; 0)">
      <Real unit="s" start="2"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="plant.tau_a" valueReference="21" causality="parameter" variability="fixed" initial="exact" description="Average dwell time of the random law (tau_a &gt; 0)">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="plant.N0" valueReference="22" causality="parameter" variability="fixed" initial="exact" description="Chatter bound of the random law: N(t0, t) &lt;= N0 + (t - t0)/tau_a on every interval">
      <Integer start="2" min="1"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="plant.seed" valueReference="23" causality="parameter" variability="fixed" initial="exact" description="Seed of the random law; the same seed gives the same switching instants">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="plant.switching_law_code" valueReference="24" causality="parameter" variability="fixed" initial="exact" description="switching_law as a plain Integer, for tools that do not read Enumerations: 0 = as switching_law says (default), 1 = periodic, 2 = random, 3 = external; any other value overrides switching_law">
      <Integer start="0" min="0" max="3"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="controller.r" valueReference="25" causality="input" variability="continuous" description="Reference angle, used only when internal_reference = false">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="controller.r_dot" valueReference="26" causality="input" variability="continuous" description="First derivative of the reference, used only when internal_reference = false">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="controller.r_ddot" valueReference="27" causality="input" variability="continuous" description="Second derivative of the reference, used only when internal_reference = false">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="controller.u" valueReference="28" causality="output" variability="continuous" initial="calculated" description="Control torque of the sliding-mode law (eq. 6), direct feedthrough of the inputs">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="controller.e" valueReference="29" causality="output" variability="continuous" initial="calculated" description="Tracking error e = r - theta">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="controller.e_dot" valueReference="30" causality="output" variability="continuous" initial="calculated" description="Tracking error rate e' = r' - theta'">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="controller.s" valueReference="31" causality="output" variability="continuous" initial="calculated" description="Sliding variable s = c e + e' (eq. 5)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="controller.f_hat" valueReference="32" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the lumped disturbance f (eq. 10)">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="controller.x_hat" valueReference="33" causality="output" variability="continuous" initial="calculated" description="Observer estimate of e' (eq. 11)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="controller.c" valueReference="34" causality="parameter" variability="tunable" initial="exact" description="Slope of the sliding surface (c &gt; 0)">
      <Real unit="1/s" start="2.5"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="controller.k_f" valueReference="35" causality="parameter" variability="tunable" initial="exact" description="Switching gain of the sgn(s) term (k_f &gt;= 0), also of the saturation, tanh and exponential laws; the sliding condition needs k_f &gt; |f - f_hat|">
      <Real unit="rad/s2" start="0.25"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="controller.k1" valueReference="36" causality="parameter" variability="fixed" initial="exact" description="Observer gain k1 (k1 &gt; 0); observer error poles are the roots of s^2 + k2 s + k1">
      <Real unit="1/s2" start="1200"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="controller.k2" valueReference="37" causality="parameter" variability="fixed" initial="exact" description="Observer gain k2 (k2 &gt; 0)">
      <Real unit="1/s" start="250"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="controller.use_observer" valueReference="38" causality="parameter" variability="tunable" initial="exact" description="Feed the observer estimate f_hat into the law (false reproduces the controller without observer; the observer still runs)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="controller.a1" valueReference="39" causality="parameter" variability="fixed" initial="exact" description="Nominal input gain a of mode 1 (a &gt; 0)">
      <Real unit="rad/(N.m.s2)" start="6"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="controller.a2" valueReference="40" causality="parameter" variability="fixed" initial="exact" description="Nominal input gain a of mode 2 (a &gt; 0)">
      <Real unit="rad/(N.m.s2)" start="8"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="controller.b1" valueReference="41" causality="parameter" variability="fixed" initial="exact" description="Nominal damping b of mode 1">
      <Real unit="1/s" min="0" start="12"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="controller.b2" valueReference="42" causality="parameter" variability="fixed" initial="exact" description="Nominal damping b of mode 2">
      <Real unit="1/s" min="0" start="15"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="controller.f_hat_start" valueReference="43" causality="parameter" variability="fixed" initial="exact" description="Initial observer estimate of f">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="controller.x_hat_start" valueReference="44" causality="parameter" variability="fixed" initial="exact" description="Initial observer estimate of e'">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="controller.internal_reference" valueReference="45" causality="parameter" variability="fixed" initial="exact" description="Use the internal reference r = r_amplitude sin(r_frequency t + r_phase) instead of the inputs r, r_dot, r_ddot">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="controller.r_amplitude" valueReference="46" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the internal reference">
      <Real unit="rad" start="1"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="controller.r_frequency" valueReference="47" causality="parameter" variability="fixed" initial="exact" description="Angular frequency of the internal reference">
      <Real unit="rad/s" start="1"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="controller.r_phase" valueReference="48" causality="parameter" variability="fixed" initial="exact" description="Phase of the internal reference">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="controller.reaching_law" valueReference="49" causality="parameter" variability="fixed" initial="exact" description="The reaching term R(s) of the law">
      <Enumeration declaredType="ReachingLaw" start="1"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="controller.phi" valueReference="50" causality="parameter" variability="tunable" initial="exact" description="Boundary layer of the saturation and tanh laws (phi &gt; 0)">
      <Real unit="rad/s" start="0.05"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="controller.q" valueReference="51" causality="parameter" variability="tunable" initial="exact" description="Proportional rate of the exponential law (q &gt;= 0)">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="controller.st_alpha" valueReference="52" causality="parameter" variability="tunable" initial="exact" description="Super-twisting gain alpha of alpha sqrt(|s|) sgn(s) (&gt;= 0)">
      <Real unit="rad^0.5/s^1.5" start="1.5"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="controller.st_beta" valueReference="53" causality="parameter" variability="tunable" initial="exact" description="Super-twisting gain beta of v' = beta sgn(s) (&gt;= 0), integrated over each step as v_(k+1) = v_k + h beta sgn(s_k); for |df/dt| &lt;= L the usual sufficient condition is beta &gt; L and st_alpha &gt; 1.5 sqrt(L), not enforced">
      <Real unit="rad/s3" start="1.1"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="controller.u_min" valueReference="54" causality="parameter" variability="tunable" initial="exact" description="Lowest torque the actuator applies (u_min &lt;= u_max; the default is no limit)">
      <Real unit="N.m" start="-1.7976931348623157e308"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="controller.u_max" valueReference="55" causality="parameter" variability="tunable" initial="exact" description="Highest torque the actuator applies (the default is no limit)">
      <Real unit="N.m" start="1.7976931348623157e308"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="controller.du_max" valueReference="56" causality="parameter" variability="tunable" initial="exact" description="Largest rate of change of the applied torque between communication points (du_max &gt; 0; the default is no limit)">
      <Real unit="N.m/s" start="1.7976931348623157e308"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="controller.observer_init" valueReference="57" causality="parameter" variability="fixed" initial="exact" description="Where the observer's x_hat starts">
      <Enumeration declaredType="ObserverInit" start="1"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="controller.observer_mode" valueReference="58" causality="parameter" variability="fixed" initial="exact" description="One observer, or one per mode">
      <Enumeration declaredType="ObserverMode" start="1"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="controller.u_demand" valueReference="59" causality="output" variability="continuous" initial="calculated" description="The torque the law demands, before the actuator's rate and range limits">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="controller.u_saturated" valueReference="60" causality="output" variability="discrete" initial="calculated" description="Whether a limit holds the applied u away from u_demand">
      <Boolean/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="controller.monitor_start" valueReference="61" causality="parameter" variability="fixed" initial="exact" description="Settle time of the tracking measures e_rms, e_abs_max and u_variation_per_s: they count the samples from this time on (monitor_start &gt;= 0)">
      <Real unit="s" min="0" start="2.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="controller.e_rms" valueReference="62" causality="output" variability="continuous" initial="calculated" description="Rms of e over the controller's samples from monitor_start to now, this point included (0 before monitor_start)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="controller.e_abs_max" valueReference="63" causality="output" variability="continuous" initial="calculated" description="Largest |e| over the controller's samples from monitor_start to now, this point included (0 before monitor_start)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="controller.u_variation_per_s" valueReference="64" causality="output" variability="continuous" initial="calculated" description="Total variation of the applied u over consecutive samples from monitor_start to now, divided by the time since monitor_start: the chattering index (0 until then)">
      <Real unit="N.m/s"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies="3"/>
      <Unknown index="7" dependencies="3"/>
      <Unknown index="29" dependencies="3 26 27 28"/>
      <Unknown index="30" dependencies="26"/>
      <Unknown index="31" dependencies="27"/>
      <Unknown index="32" dependencies="26 27"/>
      <Unknown index="33" dependencies="3"/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="60" dependencies="3 26 27 28"/>
      <Unknown index="61" dependencies="3 26 27 28"/>
      <Unknown index="63" dependencies="26"/>
      <Unknown index="64" dependencies="26"/>
      <Unknown index="65" dependencies="3 26 27 28"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4" dependencies="17"/>
      <Unknown index="5" dependencies="18"/>
      <Unknown index="6" dependencies="3 19 20 25"/>
      <Unknown index="7" dependencies="3 12 13 14 15 16 19 20 25"/>
      <Unknown index="29" dependencies="3 17 18 19 20 25 26 27 28 35 36 39 40 41 42 43 44 46 47 48 49 50 51 52 53 55 56"/>
      <Unknown index="30" dependencies="17 26 46 47 48 49"/>
      <Unknown index="31" dependencies="18 27 46 47 48 49"/>
      <Unknown index="32" dependencies="17 18 26 27 35 46 47 48 49"/>
      <Unknown index="33" dependencies="44"/>
      <Unknown index="34" dependencies="45"/>
      <Unknown index="60" dependencies="3 17 18 19 20 25 26 27 28 35 36 39 40 41 42 43 44 46 47 48 49 50 51 52 53"/>
      <Unknown index="61" dependencies="3 17 18 19 20 25 26 27 28 35 36 39 40 41 42 43 44 46 47 48 49 50 51 52 53 55 56"/>
      <Unknown index="63" dependencies="17 26 46 47 48 49 62"/>
      <Unknown index="64" dependencies="17 26 46 47 48 49 62"/>
      <Unknown index="65" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
