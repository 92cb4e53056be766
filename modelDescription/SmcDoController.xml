<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="SmcDoController"
  guid="{25ae878b-95a2-dfc4-eb09-2a17d6bb2540}"
  description="Sliding-mode switching controller u = (c e' + r'' + b_i theta' + f_hat + k_f sgn(s)) / a_i, s = c e + e', with a disturbance observer that estimates the lumped disturbance f"
  author="smc-fmu contributors"
  version="0.1.0"
  generationTool="smc-fmu fmu-package"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <ModelExchange
    modelIdentifier="SmcDoController"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>

  <CoSimulation
    modelIdentifier="SmcDoController"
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
    <Unit name="1/s2"><BaseUnit s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="rad/s2"><BaseUnit rad="1" s="-2"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="rad/(N.m.s2)"><BaseUnit rad="1" kg="-1" m="-2"/></Unit>
    <Unit name="N.m/s"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="rad/s3"><BaseUnit rad="1" s="-3"/></Unit>
    <!-- alpha sqrt(|s|) is in rad/s2 with s in rad/s: a half power, which BaseUnit cannot state -->
    <Unit name="rad^0.5/s^1.5"/>
  </UnitDefinitions>

  <TypeDefinitions>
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
    <Category name="logEvents" description="Lifecycle events"/>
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
    <ScalarVariable name="theta" valueReference="1" causality="input" variability="continuous" description="Measured joint angle">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="omega" valueReference="2" causality="input" variability="continuous" description="Measured joint angular velocity theta'">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="sigma" valueReference="3" causality="input" variability="discrete" description="Active mode of the plant (1 to n_modes): selects the nominal a_i, b_i">
      <Integer start="1" min="1" max="8"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="r" valueReference="4" causality="input" variability="continuous" description="Reference angle, used only when internal_reference = false">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="r_dot" valueReference="5" causality="input" variability="continuous" description="First derivative of the reference, used only when internal_reference = false">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="r_ddot" valueReference="6" causality="input" variability="continuous" description="Second derivative of the reference, used only when internal_reference = false">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="u" valueReference="7" causality="output" variability="discrete" initial="calculated" description="Control torque of the sliding-mode law (eq. 6), direct feedthrough of the inputs">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="e" valueReference="8" causality="output" variability="discrete" initial="calculated" description="Tracking error e = r - theta">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="e_dot" valueReference="9" causality="output" variability="discrete" initial="calculated" description="Tracking error rate e' = r' - theta'">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="s" valueReference="10" causality="output" variability="discrete" initial="calculated" description="Sliding variable s = c e + e' (eq. 5)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="f_hat" valueReference="11" causality="output" variability="discrete" initial="calculated" description="Observer estimate of the lumped disturbance f (eq. 10)">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="x_hat" valueReference="12" causality="output" variability="discrete" initial="calculated" description="Observer estimate of e' (eq. 11)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="c" valueReference="13" causality="parameter" variability="tunable" initial="exact" description="Slope of the sliding surface (c > 0)">
      <Real unit="1/s" min="1e-60" start="2.5"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="k_f" valueReference="14" causality="parameter" variability="tunable" initial="exact" description="Switching gain of the sgn(s) term (k_f >= 0), also of the saturation, tanh and exponential laws; the sliding condition needs k_f > |f - f_hat|">
      <Real unit="rad/s2" min="0" start="0.25"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="k1" valueReference="15" causality="parameter" variability="fixed" initial="exact" description="Observer gain k1 (k1 > 0); observer error poles are the roots of s^2 + k2 s + k1">
      <Real unit="1/s2" min="1e-60" start="1200"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="k2" valueReference="16" causality="parameter" variability="fixed" initial="exact" description="Observer gain k2 (k2 > 0)">
      <Real unit="1/s" min="1e-60" start="250"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="use_observer" valueReference="17" causality="parameter" variability="tunable" initial="exact" description="Feed the observer estimate f_hat into the law (false reproduces the controller without observer; the observer still runs)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="a1" valueReference="18" causality="parameter" variability="fixed" initial="exact" description="Nominal input gain a of mode 1 (a > 0)">
      <Real unit="rad/(N.m.s2)" start="6"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="a2" valueReference="19" causality="parameter" variability="fixed" initial="exact" description="Nominal input gain a of mode 2 (a > 0)">
      <Real unit="rad/(N.m.s2)" start="8"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="b1" valueReference="20" causality="parameter" variability="fixed" initial="exact" description="Nominal damping b of mode 1">
      <Real unit="1/s" min="0" start="12"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="b2" valueReference="21" causality="parameter" variability="fixed" initial="exact" description="Nominal damping b of mode 2">
      <Real unit="1/s" min="0" start="15"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="f_hat_start" valueReference="22" causality="parameter" variability="fixed" initial="exact" description="Initial observer estimate of f">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="x_hat_start" valueReference="23" causality="parameter" variability="fixed" initial="exact" description="Initial observer estimate of e'">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="internal_reference" valueReference="24" causality="parameter" variability="fixed" initial="exact" description="Use the internal reference r = r_amplitude sin(r_frequency t + r_phase) instead of the inputs r, r_dot, r_ddot">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="r_amplitude" valueReference="25" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the internal reference">
      <Real unit="rad" start="1"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="r_frequency" valueReference="26" causality="parameter" variability="fixed" initial="exact" description="Angular frequency of the internal reference">
      <Real unit="rad/s" start="1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="r_phase" valueReference="27" causality="parameter" variability="fixed" initial="exact" description="Phase of the internal reference">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="reaching_law" valueReference="28" causality="parameter" variability="fixed" initial="exact" description="The reaching term R(s) of the law">
      <Enumeration declaredType="ReachingLaw" start="1"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="phi" valueReference="29" causality="parameter" variability="tunable" initial="exact" description="Boundary layer of the saturation and tanh laws (phi > 0)">
      <Real unit="rad/s" min="1e-60" start="0.05"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="q" valueReference="30" causality="parameter" variability="tunable" initial="exact" description="Proportional rate of the exponential law (q >= 0)">
      <Real unit="1/s" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="st_alpha" valueReference="31" causality="parameter" variability="tunable" initial="exact" description="Super-twisting gain alpha of alpha sqrt(|s|) sgn(s) (>= 0)">
      <Real unit="rad^0.5/s^1.5" min="0" start="1.5"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="st_beta" valueReference="32" causality="parameter" variability="tunable" initial="exact" description="Super-twisting gain beta of v' = beta sgn(s) (>= 0), integrated over each step as v_(k+1) = v_k + h beta sgn(s_k); for |df/dt| &lt;= L the usual sufficient condition is beta &gt; L and st_alpha &gt; 1.5 sqrt(L), not enforced">
      <Real unit="rad/s3" min="0" start="1.1"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="u_min" valueReference="33" causality="parameter" variability="tunable" initial="exact" description="Lowest torque the actuator applies (u_min &lt;= u_max; the default is no limit)">
      <Real unit="N.m" start="-1.7976931348623157e308"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="u_max" valueReference="34" causality="parameter" variability="tunable" initial="exact" description="Highest torque the actuator applies (the default is no limit)">
      <Real unit="N.m" start="1.7976931348623157e308"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="du_max" valueReference="35" causality="parameter" variability="tunable" initial="exact" description="Largest rate of change of the applied torque between communication points (du_max > 0; the default is no limit)">
      <Real unit="N.m/s" min="1e-60" start="1.7976931348623157e308"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="observer_init" valueReference="36" causality="parameter" variability="fixed" initial="exact" description="Where the observer's x_hat starts">
      <Enumeration declaredType="ObserverInit" start="1"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="observer_mode" valueReference="37" causality="parameter" variability="fixed" initial="exact" description="One observer, or one per mode">
      <Enumeration declaredType="ObserverMode" start="1"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="u_demand" valueReference="38" causality="output" variability="discrete" initial="calculated" description="The torque the law demands, before the actuator's rate and range limits">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="u_saturated" valueReference="39" causality="output" variability="discrete" initial="calculated" description="Whether a limit holds the applied u away from u_demand">
      <Boolean/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="monitor_start" valueReference="40" causality="parameter" variability="fixed" initial="exact" description="Settle time of the tracking measures e_rms, e_abs_max and u_variation_per_s: they count the samples from this time on (monitor_start >= 0)">
      <Real unit="s" min="0" start="2.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="e_rms" valueReference="41" causality="output" variability="discrete" initial="calculated" description="Rms of e over the controller's samples from monitor_start to now, this point included (0 before monitor_start)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="e_abs_max" valueReference="42" causality="output" variability="discrete" initial="calculated" description="Largest |e| over the controller's samples from monitor_start to now, this point included (0 before monitor_start)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="u_variation_per_s" valueReference="43" causality="output" variability="discrete" initial="calculated" description="Total variation of the applied u over consecutive samples from monitor_start to now, divided by the time since monitor_start: the chattering index (0 until then)">
      <Real unit="N.m/s"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="n_modes" valueReference="44" causality="parameter" variability="fixed" initial="exact" description="Number of modes (1 to 8) of the plant: sigma ranges over 1..n_modes">
      <Integer start="2" min="1" max="8"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="a3" valueReference="45" causality="parameter" variability="fixed" initial="exact" description="Nominal input gain a of mode 3 (a > 0)">
      <Real unit="rad/(N.m.s2)" start="5"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="a4" valueReference="46" causality="parameter" variability="fixed" initial="exact" description="Nominal input gain a of mode 4 (a > 0)">
      <Real unit="rad/(N.m.s2)" start="10"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="a5" valueReference="47" causality="parameter" variability="fixed" initial="exact" description="Nominal input gain a of mode 5 (a > 0)">
      <Real unit="rad/(N.m.s2)" start="4"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="a6" valueReference="48" causality="parameter" variability="fixed" initial="exact" description="Nominal input gain a of mode 6 (a > 0)">
      <Real unit="rad/(N.m.s2)" start="12.5"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="a7" valueReference="49" causality="parameter" variability="fixed" initial="exact" description="Nominal input gain a of mode 7 (a > 0)">
      <Real unit="rad/(N.m.s2)" start="6.25"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="a8" valueReference="50" causality="parameter" variability="fixed" initial="exact" description="Nominal input gain a of mode 8 (a > 0)">
      <Real unit="rad/(N.m.s2)" start="2.5"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="b3" valueReference="51" causality="parameter" variability="fixed" initial="exact" description="Nominal damping b of mode 3">
      <Real unit="1/s" min="0" start="10"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="b4" valueReference="52" causality="parameter" variability="fixed" initial="exact" description="Nominal damping b of mode 4">
      <Real unit="1/s" min="0" start="18"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="b5" valueReference="53" causality="parameter" variability="fixed" initial="exact" description="Nominal damping b of mode 5">
      <Real unit="1/s" min="0" start="9"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="b6" valueReference="54" causality="parameter" variability="fixed" initial="exact" description="Nominal damping b of mode 6">
      <Real unit="1/s" min="0" start="20"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="b7" valueReference="55" causality="parameter" variability="fixed" initial="exact" description="Nominal damping b of mode 7">
      <Real unit="1/s" min="0" start="12.5"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="b8" valueReference="56" causality="parameter" variability="fixed" initial="exact" description="Nominal damping b of mode 8">
      <Real unit="1/s" min="0" start="6"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="sample_period" valueReference="57" causality="parameter" variability="fixed" initial="exact" description="Model Exchange only: the controller samples its inputs and updates its outputs and states at the time events t0 + k sample_period (in co-simulation each communication point is a sample; sample_period > 0)">
      <Real unit="s" min="1e-60" start="0.001"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies="2 3 4 5 6 7"/>
      <Unknown index="9" dependencies="2 5"/>
      <Unknown index="10" dependencies="3 6"/>
      <Unknown index="11" dependencies="2 3 5 6"/>
      <Unknown index="12" dependencies="4"/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="39" dependencies="2 3 4 5 6 7"/>
      <Unknown index="40" dependencies="2 3 4 5 6 7"/>
      <Unknown index="42" dependencies="2 5"/>
      <Unknown index="43" dependencies="2 5"/>
      <Unknown index="44" dependencies="2 3 4 5 6 7"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8" dependencies="2 3 4 5 6 7 14 15 18 19 20 21 22 23 25 26 27 28 29 30 31 32 34 35 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="9" dependencies="2 5 25 26 27 28"/>
      <Unknown index="10" dependencies="3 6 25 26 27 28"/>
      <Unknown index="11" dependencies="2 3 5 6 14 25 26 27 28"/>
      <Unknown index="12" dependencies="23"/>
      <Unknown index="13" dependencies="24"/>
      <Unknown index="39" dependencies="2 3 4 5 6 7 14 15 18 19 20 21 22 23 25 26 27 28 29 30 31 32 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="40" dependencies="2 3 4 5 6 7 14 15 18 19 20 21 22 23 25 26 27 28 29 30 31 32 34 35 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="42" dependencies="2 5 25 26 27 28 41"/>
      <Unknown index="43" dependencies="2 5 25 26 27 28 41"/>
      <Unknown index="44" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
