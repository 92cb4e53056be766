<?xml version="1.0" encoding="UTF-8"?>
<!-- Composed by the packager (fmu-package compose) from ClosedLoop.toml and the components' descriptions. Do not edit. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="ClosedLoop"
  guid="{557aed1d-6ab4-dcf8-4f28-446d4c919489}"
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
    <Unit name="1"/>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="1/s2"><BaseUnit s="-2"/></Unit>
    <Unit name="N.m/s"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="rad/s3"><BaseUnit rad="1" s="-3"/></Unit>
    <Unit name="rad^0.5/s^1.5"/>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="SwitchingLaw" description="How the active mode sigma(t) is chosen">
      <Enumeration>
        <Item name="periodic" value="1" description="Cycle through the modes 1, 2, ..., n_modes, one every tau_D seconds"/>
        <Item name="random" value="2" description="Random switching with average dwell time tau_a and chatter bound N0, each switch to a mode drawn uniformly among the other ones, reproducible from seed"/>
        <Item name="external" value="3" description="The mode is the input mode_in, held over each communication step"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="PlantModel" description="Which equations the modes follow">
      <Enumeration>
        <Item name="lumped" value="1" description="Eq. (3): theta'' = -b_i theta' + a_i u - f_i(t), f_i(t) = f_offset_i + f_amplitude_i sin(f_frequency t), integrated in closed form"/>
        <Item name="physical" value="2" description="Eq. (1): (I_i + dI_i) theta'' + (d_i + dd_i) theta' + delta0_i theta + m_i l_i g cos(theta) = u - F_v_i theta' - F_c_i tanh(theta'/v_s), integrated with error control (rtol, atol)"/>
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
    <ScalarVariable name="plant.mode_in" valueReference="2" causality="input" variability="discrete" description="Commanded mode (1 to n_modes), used only when switching_law = external">
      <Integer start="1" min="1" max="8"/>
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
    <ScalarVariable name="plant.sigma" valueReference="5" causality="output" variability="discrete" initial="calculated" description="Active mode (1 to n_modes)">
      <Integer min="1" max="8"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="plant.f" valueReference="6" causality="output" variability="continuous" initial="calculated" description="Lumped disturbance of the active mode: f_i(t) = f_offset_i + f_amplitude_i sin(f_frequency t) in the lumped model, the f of eq. (4) from the physics in the physical one (then it depends on u through theta'')">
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
    <ScalarVariable name="plant.mode_start" valueReference="18" causality="parameter" variability="fixed" initial="exact" description="Mode active at the start time (periodic and random laws; 1 to n_modes)">
      <Integer start="1" min="1" max="8"/>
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
    <ScalarVariable name="plant.n_modes" valueReference="25" causality="parameter" variability="fixed" initial="exact" description="Number of modes (1 to 8): sigma, mode_in and mode_start range over 1..n_modes; modes above n_modes are unused">
      <Integer start="2" min="1" max="8"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="plant.plant_model" valueReference="26" causality="parameter" variability="fixed" initial="exact" description="Which equations the modes follow: lumped (eq. 3 with f_i(t)) or physical (eq. 1)">
      <Enumeration declaredType="PlantModel" start="1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="plant.a3" valueReference="27" causality="parameter" variability="fixed" initial="exact" description="Input gain a = 1/I of mode 3 (a &gt; 0; lumped model)">
      <Real unit="rad/(N.m.s2)" start="5"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="plant.a4" valueReference="28" causality="parameter" variability="fixed" initial="exact" description="Input gain a = 1/I of mode 4 (a &gt; 0; lumped model)">
      <Real unit="rad/(N.m.s2)" start="10"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="plant.a5" valueReference="29" causality="parameter" variability="fixed" initial="exact" description="Input gain a = 1/I of mode 5 (a &gt; 0; lumped model)">
      <Real unit="rad/(N.m.s2)" start="4"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="plant.a6" valueReference="30" causality="parameter" variability="fixed" initial="exact" description="Input gain a = 1/I of mode 6 (a &gt; 0; lumped model)">
      <Real unit="rad/(N.m.s2)" start="12.5"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="plant.a7" valueReference="31" causality="parameter" variability="fixed" initial="exact" description="Input gain a = 1/I of mode 7 (a &gt; 0; lumped model)">
      <Real unit="rad/(N.m.s2)" start="6.25"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="plant.a8" valueReference="32" causality="parameter" variability="fixed" initial="exact" description="Input gain a = 1/I of mode 8 (a &gt; 0; lumped model)">
      <Real unit="rad/(N.m.s2)" start="2.5"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="plant.b3" valueReference="33" causality="parameter" variability="fixed" initial="exact" description="Viscous damping b = d/I of mode 3 (b &gt;= 0; lumped model)">
      <Real unit="1/s" min="0" start="10"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="plant.b4" valueReference="34" causality="parameter" variability="fixed" initial="exact" description="Viscous damping b = d/I of mode 4 (b &gt;= 0; lumped model)">
      <Real unit="1/s" min="0" start="18"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="plant.b5" valueReference="35" causality="parameter" variability="fixed" initial="exact" description="Viscous damping b = d/I of mode 5 (b &gt;= 0; lumped model)">
      <Real unit="1/s" min="0" start="9"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="plant.b6" valueReference="36" causality="parameter" variability="fixed" initial="exact" description="Viscous damping b = d/I of mode 6 (b &gt;= 0; lumped model)">
      <Real unit="1/s" min="0" start="20"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="plant.b7" valueReference="37" causality="parameter" variability="fixed" initial="exact" description="Viscous damping b = d/I of mode 7 (b &gt;= 0; lumped model)">
      <Real unit="1/s" min="0" start="12.5"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="plant.b8" valueReference="38" causality="parameter" variability="fixed" initial="exact" description="Viscous damping b = d/I of mode 8 (b &gt;= 0; lumped model)">
      <Real unit="1/s" min="0" start="6"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="plant.f_offset3" valueReference="39" causality="parameter" variability="fixed" initial="exact" description="Constant part of the disturbance of mode 3 (lumped model)">
      <Real unit="rad/s2" start="3.5"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="plant.f_offset4" valueReference="40" causality="parameter" variability="fixed" initial="exact" description="Constant part of the disturbance of mode 4 (lumped model)">
      <Real unit="rad/s2" start="1.5"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="plant.f_offset5" valueReference="41" causality="parameter" variability="fixed" initial="exact" description="Constant part of the disturbance of mode 5 (lumped model)">
      <Real unit="rad/s2" start="4"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="plant.f_offset6" valueReference="42" causality="parameter" variability="fixed" initial="exact" description="Constant part of the disturbance of mode 6 (lumped model)">
      <Real unit="rad/s2" start="1.2"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="plant.f_offset7" valueReference="43" causality="parameter" variability="fixed" initial="exact" description="Constant part of the disturbance of mode 7 (lumped model)">
      <Real unit="rad/s2" start="2.8"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="plant.f_offset8" valueReference="44" causality="parameter" variability="fixed" initial="exact" description="Constant part of the disturbance of mode 8 (lumped model)">
      <Real unit="rad/s2" start="5"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="plant.f_amplitude3" valueReference="45" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the sinusoidal part of the disturbance of mode 3 (lumped model)">
      <Real unit="rad/s2" start="0.35"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="plant.f_amplitude4" valueReference="46" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the sinusoidal part of the disturbance of mode 4 (lumped model)">
      <Real unit="rad/s2" start="0.15"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="plant.f_amplitude5" valueReference="47" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the sinusoidal part of the disturbance of mode 5 (lumped model)">
      <Real unit="rad/s2" start="0.4"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="plant.f_amplitude6" valueReference="48" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the sinusoidal part of the disturbance of mode 6 (lumped model)">
      <Real unit="rad/s2" start="0.12"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="plant.f_amplitude7" valueReference="49" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the sinusoidal part of the disturbance of mode 7 (lumped model)">
      <Real unit="rad/s2" start="0.28"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="plant.f_amplitude8" valueReference="50" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the sinusoidal part of the disturbance of mode 8 (lumped model)">
      <Real unit="rad/s2" start="0.5"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="plant.g" valueReference="51" causality="parameter" variability="fixed" initial="exact" description="Gravitational acceleration of the physical model (eq. 1)">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="plant.v_s" valueReference="52" causality="parameter" variability="fixed" initial="exact" description="Velocity over which the Coulomb friction F_c tanh(theta'/v_s) changes sign (v_s &gt; 0; physical model)">
      <Real unit="rad/s" start="0.01"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="plant.rtol" valueReference="53" causality="parameter" variability="fixed" initial="exact" description="Relative tolerance of the physical model's integrator (Dormand-Prince 5(4), error-controlled; 2.2e-14 &lt;= rtol &lt; 1)">
      <Real unit="1" start="1e-10"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="plant.atol" valueReference="54" causality="parameter" variability="fixed" initial="exact" description="Absolute tolerance of the physical model's integrator, the same number for theta in rad and theta' in rad/s (0 &lt; atol &lt; 1)">
      <Real unit="rad" start="1e-12"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="plant.I1" valueReference="55" causality="parameter" variability="fixed" initial="exact" description="Nominal moment of inertia I of mode 1 (I &gt; 0; physical model; the controller's a = 1/I)">
      <Real unit="kg.m2" start="0.16666666666666666"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="plant.I2" valueReference="56" causality="parameter" variability="fixed" initial="exact" description="Nominal moment of inertia I of mode 2 (I &gt; 0; physical model; the controller's a = 1/I)">
      <Real unit="kg.m2" start="0.125"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="plant.I3" valueReference="57" causality="parameter" variability="fixed" initial="exact" description="Nominal moment of inertia I of mode 3 (I &gt; 0; physical model; the controller's a = 1/I)">
      <Real unit="kg.m2" start="0.2"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="plant.I4" valueReference="58" causality="parameter" variability="fixed" initial="exact" description="Nominal moment of inertia I of mode 4 (I &gt; 0; physical model; the controller's a = 1/I)">
      <Real unit="kg.m2" start="0.1"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="plant.I5" valueReference="59" causality="parameter" variability="fixed" initial="exact" description="Nominal moment of inertia I of mode 5 (I &gt; 0; physical model; the controller's a = 1/I)">
      <Real unit="kg.m2" start="0.25"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="plant.I6" valueReference="60" causality="parameter" variability="fixed" initial="exact" description="Nominal moment of inertia I of mode 6 (I &gt; 0; physical model; the controller's a = 1/I)">
      <Real unit="kg.m2" start="0.08"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="plant.I7" valueReference="61" causality="parameter" variability="fixed" initial="exact" description="Nominal moment of inertia I of mode 7 (I &gt; 0; physical model; the controller's a = 1/I)">
      <Real unit="kg.m2" start="0.16"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="plant.I8" valueReference="62" causality="parameter" variability="fixed" initial="exact" description="Nominal moment of inertia I of mode 8 (I &gt; 0; physical model; the controller's a = 1/I)">
      <Real unit="kg.m2" start="0.4"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="plant.dI1" valueReference="63" causality="parameter" variability="fixed" initial="exact" description="Inertia error dI of mode 1: the true inertia is I + dI (I + dI &gt; 0; physical model)">
      <Real unit="kg.m2" start="0.016666666666666666"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="plant.dI2" valueReference="64" causality="parameter" variability="fixed" initial="exact" description="Inertia error dI of mode 2: the true inertia is I + dI (I + dI &gt; 0; physical model)">
      <Real unit="kg.m2" start="0.0125"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="plant.dI3" valueReference="65" causality="parameter" variability="fixed" initial="exact" description="Inertia error dI of mode 3: the true inertia is I + dI (I + dI &gt; 0; physical model)">
      <Real unit="kg.m2" start="0.02"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="plant.dI4" valueReference="66" causality="parameter" variability="fixed" initial="exact" description="Inertia error dI of mode 4: the true inertia is I + dI (I + dI &gt; 0; physical model)">
      <Real unit="kg.m2" start="0.01"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="plant.dI5" valueReference="67" causality="parameter" variability="fixed" initial="exact" description="Inertia error dI of mode 5: the true inertia is I + dI (I + dI &gt; 0; physical model)">
      <Real unit="kg.m2" start="0.025"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="plant.dI6" valueReference="68" causality="parameter" variability="fixed" initial="exact" description="Inertia error dI of mode 6: the true inertia is I + dI (I + dI &gt; 0; physical model)">
      <Real unit="kg.m2" start="0.008"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="plant.dI7" valueReference="69" causality="parameter" variability="fixed" initial="exact" description="Inertia error dI of mode 7: the true inertia is I + dI (I + dI &gt; 0; physical model)">
      <Real unit="kg.m2" start="0.016"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="plant.dI8" valueReference="70" causality="parameter" variability="fixed" initial="exact" description="Inertia error dI of mode 8: the true inertia is I + dI (I + dI &gt; 0; physical model)">
      <Real unit="kg.m2" start="0.04"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="plant.d1" valueReference="71" causality="parameter" variability="fixed" initial="exact" description="Nominal viscous friction coefficient d of mode 1 (d &gt;= 0; physical model; the controller's b = d/I)">
      <Real unit="N.m.s/rad" min="0" start="2"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="plant.d2" valueReference="72" causality="parameter" variability="fixed" initial="exact" description="Nominal viscous friction coefficient d of mode 2 (d &gt;= 0; physical model; the controller's b = d/I)">
      <Real unit="N.m.s/rad" min="0" start="1.875"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="plant.d3" valueReference="73" causality="parameter" variability="fixed" initial="exact" description="Nominal viscous friction coefficient d of mode 3 (d &gt;= 0; physical model; the controller's b = d/I)">
      <Real unit="N.m.s/rad" min="0" start="2"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="plant.d4" valueReference="74" causality="parameter" variability="fixed" initial="exact" description="Nominal viscous friction coefficient d of mode 4 (d &gt;= 0; physical model; the controller's b = d/I)">
      <Real unit="N.m.s/rad" min="0" start="1.8"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="plant.d5" valueReference="75" causality="parameter" variability="fixed" initial="exact" description="Nominal viscous friction coefficient d of mode 5 (d &gt;= 0; physical model; the controller's b = d/I)">
      <Real unit="N.m.s/rad" min="0" start="2.25"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="plant.d6" valueReference="76" causality="parameter" variability="fixed" initial="exact" description="Nominal viscous friction coefficient d of mode 6 (d &gt;= 0; physical model; the controller's b = d/I)">
      <Real unit="N.m.s/rad" min="0" start="1.6"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="plant.d7" valueReference="77" causality="parameter" variability="fixed" initial="exact" description="Nominal viscous friction coefficient d of mode 7 (d &gt;= 0; physical model; the controller's b = d/I)">
      <Real unit="N.m.s/rad" min="0" start="2"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="plant.d8" valueReference="78" causality="parameter" variability="fixed" initial="exact" description="Nominal viscous friction coefficient d of mode 8 (d &gt;= 0; physical model; the controller's b = d/I)">
      <Real unit="N.m.s/rad" min="0" start="2.4"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="plant.dd1" valueReference="79" causality="parameter" variability="fixed" initial="exact" description="Error dd of the viscous friction coefficient of mode 1 (physical model)">
      <Real unit="N.m.s/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="plant.dd2" valueReference="80" causality="parameter" variability="fixed" initial="exact" description="Error dd of the viscous friction coefficient of mode 2 (physical model)">
      <Real unit="N.m.s/rad" start="0.1875"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="plant.dd3" valueReference="81" causality="parameter" variability="fixed" initial="exact" description="Error dd of the viscous friction coefficient of mode 3 (physical model)">
      <Real unit="N.m.s/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="plant.dd4" valueReference="82" causality="parameter" variability="fixed" initial="exact" description="Error dd of the viscous friction coefficient of mode 4 (physical model)">
      <Real unit="N.m.s/rad" start="0.18"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="plant.dd5" valueReference="83" causality="parameter" variability="fixed" initial="exact" description="Error dd of the viscous friction coefficient of mode 5 (physical model)">
      <Real unit="N.m.s/rad" start="0.225"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="plant.dd6" valueReference="84" causality="parameter" variability="fixed" initial="exact" description="Error dd of the viscous friction coefficient of mode 6 (physical model)">
      <Real unit="N.m.s/rad" start="0.16"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="plant.dd7" valueReference="85" causality="parameter" variability="fixed" initial="exact" description="Error dd of the viscous friction coefficient of mode 7 (physical model)">
      <Real unit="N.m.s/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="plant.dd8" valueReference="86" causality="parameter" variability="fixed" initial="exact" description="Error dd of the viscous friction coefficient of mode 8 (physical model)">
      <Real unit="N.m.s/rad" start="0.24"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="plant.delta0_1" valueReference="87" causality="parameter" variability="fixed" initial="exact" description="Elastic coefficient delta0 of mode 1 (physical model)">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="plant.delta0_2" valueReference="88" causality="parameter" variability="fixed" initial="exact" description="Elastic coefficient delta0 of mode 2 (physical model)">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="plant.delta0_3" valueReference="89" causality="parameter" variability="fixed" initial="exact" description="Elastic coefficient delta0 of mode 3 (physical model)">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="plant.delta0_4" valueReference="90" causality="parameter" variability="fixed" initial="exact" description="Elastic coefficient delta0 of mode 4 (physical model)">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="plant.delta0_5" valueReference="91" causality="parameter" variability="fixed" initial="exact" description="Elastic coefficient delta0 of mode 5 (physical model)">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="plant.delta0_6" valueReference="92" causality="parameter" variability="fixed" initial="exact" description="Elastic coefficient delta0 of mode 6 (physical model)">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="plant.delta0_7" valueReference="93" causality="parameter" variability="fixed" initial="exact" description="Elastic coefficient delta0 of mode 7 (physical model)">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="plant.delta0_8" valueReference="94" causality="parameter" variability="fixed" initial="exact" description="Elastic coefficient delta0 of mode 8 (physical model)">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="plant.m1" valueReference="95" causality="parameter" variability="fixed" initial="exact" description="Link mass m of mode 1 (m &gt;= 0; physical model; the defaults give I = 4/3 m l^2)">
      <Real unit="kg" min="0" start="0.5"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="plant.m2" valueReference="96" causality="parameter" variability="fixed" initial="exact" description="Link mass m of mode 2 (m &gt;= 0; physical model; the defaults give I = 4/3 m l^2)">
      <Real unit="kg" min="0" start="0.375"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="plant.m3" valueReference="97" causality="parameter" variability="fixed" initial="exact" description="Link mass m of mode 3 (m &gt;= 0; physical model; the defaults give I = 4/3 m l^2)">
      <Real unit="kg" min="0" start="0.6"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="plant.m4" valueReference="98" causality="parameter" variability="fixed" initial="exact" description="Link mass m of mode 4 (m &gt;= 0; physical model; the defaults give I = 4/3 m l^2)">
      <Real unit="kg" min="0" start="0.3"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="plant.m5" valueReference="99" causality="parameter" variability="fixed" initial="exact" description="Link mass m of mode 5 (m &gt;= 0; physical model; the defaults give I = 4/3 m l^2)">
      <Real unit="kg" min="0" start="0.75"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="plant.m6" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="Link mass m of mode 6 (m &gt;= 0; physical model; the defaults give I = 4/3 m l^2)">
      <Real unit="kg" min="0" start="0.24"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="plant.m7" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="Link mass m of mode 7 (m &gt;= 0; physical model; the defaults give I = 4/3 m l^2)">
      <Real unit="kg" min="0" start="0.48"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="plant.m8" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="Link mass m of mode 8 (m &gt;= 0; physical model; the defaults give I = 4/3 m l^2)">
      <Real unit="kg" min="0" start="1.2"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="plant.l1" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="Distance l from the joint to the centre of mass of mode 1 (l &gt; 0; physical model)">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="plant.l2" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="Distance l from the joint to the centre of mass of mode 2 (l &gt; 0; physical model)">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="plant.l3" valueReference="105" causality="parameter" variability="fixed" initial="exact" description="Distance l from the joint to the centre of mass of mode 3 (l &gt; 0; physical model)">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="plant.l4" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="Distance l from the joint to the centre of mass of mode 4 (l &gt; 0; physical model)">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="plant.l5" valueReference="107" causality="parameter" variability="fixed" initial="exact" description="Distance l from the joint to the centre of mass of mode 5 (l &gt; 0; physical model)">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="plant.l6" valueReference="108" causality="parameter" variability="fixed" initial="exact" description="Distance l from the joint to the centre of mass of mode 6 (l &gt; 0; physical model)">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="plant.l7" valueReference="109" causality="parameter" variability="fixed" initial="exact" description="Distance l from the joint to the centre of mass of mode 7 (l &gt; 0; physical model)">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="plant.l8" valueReference="110" causality="parameter" variability="fixed" initial="exact" description="Distance l from the joint to the centre of mass of mode 8 (l &gt; 0; physical model)">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="plant.F_v1" valueReference="111" causality="parameter" variability="fixed" initial="exact" description="Viscous part F_v of the friction f_c of mode 1 (F_v &gt;= 0; physical model)">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="plant.F_v2" valueReference="112" causality="parameter" variability="fixed" initial="exact" description="Viscous part F_v of the friction f_c of mode 2 (F_v &gt;= 0; physical model)">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="plant.F_v3" valueReference="113" causality="parameter" variability="fixed" initial="exact" description="Viscous part F_v of the friction f_c of mode 3 (F_v &gt;= 0; physical model)">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="plant.F_v4" valueReference="114" causality="parameter" variability="fixed" initial="exact" description="Viscous part F_v of the friction f_c of mode 4 (F_v &gt;= 0; physical model)">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="plant.F_v5" valueReference="115" causality="parameter" variability="fixed" initial="exact" description="Viscous part F_v of the friction f_c of mode 5 (F_v &gt;= 0; physical model)">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="plant.F_v6" valueReference="116" causality="parameter" variability="fixed" initial="exact" description="Viscous part F_v of the friction f_c of mode 6 (F_v &gt;= 0; physical model)">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="plant.F_v7" valueReference="117" causality="parameter" variability="fixed" initial="exact" description="Viscous part F_v of the friction f_c of mode 7 (F_v &gt;= 0; physical model)">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="plant.F_v8" valueReference="118" causality="parameter" variability="fixed" initial="exact" description="Viscous part F_v of the friction f_c of mode 8 (F_v &gt;= 0; physical model)">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="plant.F_c1" valueReference="119" causality="parameter" variability="fixed" initial="exact" description="Coulomb part F_c of the friction f_c of mode 1 (F_c &gt;= 0; physical model)">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="plant.F_c2" valueReference="120" causality="parameter" variability="fixed" initial="exact" description="Coulomb part F_c of the friction f_c of mode 2 (F_c &gt;= 0; physical model)">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="plant.F_c3" valueReference="121" causality="parameter" variability="fixed" initial="exact" description="Coulomb part F_c of the friction f_c of mode 3 (F_c &gt;= 0; physical model)">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="plant.F_c4" valueReference="122" causality="parameter" variability="fixed" initial="exact" description="Coulomb part F_c of the friction f_c of mode 4 (F_c &gt;= 0; physical model)">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="plant.F_c5" valueReference="123" causality="parameter" variability="fixed" initial="exact" description="Coulomb part F_c of the friction f_c of mode 5 (F_c &gt;= 0; physical model)">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="plant.F_c6" valueReference="124" causality="parameter" variability="fixed" initial="exact" description="Coulomb part F_c of the friction f_c of mode 6 (F_c &gt;= 0; physical model)">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="plant.F_c7" valueReference="125" causality="parameter" variability="fixed" initial="exact" description="Coulomb part F_c of the friction f_c of mode 7 (F_c &gt;= 0; physical model)">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="plant.F_c8" valueReference="126" causality="parameter" variability="fixed" initial="exact" description="Coulomb part F_c of the friction f_c of mode 8 (F_c &gt;= 0; physical model)">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="plant.plant_model_code" valueReference="127" causality="parameter" variability="fixed" initial="exact" description="plant_model as a plain Integer, for tools that do not read Enumerations: 0 = as plant_model says (default), 1 = lumped, 2 = physical; any other value overrides plant_model">
      <Integer start="0" min="0" max="2"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="controller.r" valueReference="128" causality="input" variability="continuous" description="Reference angle, used only when internal_reference = false">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="controller.r_dot" valueReference="129" causality="input" variability="continuous" description="First derivative of the reference, used only when internal_reference = false">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="controller.r_ddot" valueReference="130" causality="input" variability="continuous" description="Second derivative of the reference, used only when internal_reference = false">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="controller.u" valueReference="131" causality="output" variability="continuous" initial="calculated" description="Control torque of the sliding-mode law (eq. 6), direct feedthrough of the inputs">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="controller.e" valueReference="132" causality="output" variability="continuous" initial="calculated" description="Tracking error e = r - theta">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="controller.e_dot" valueReference="133" causality="output" variability="continuous" initial="calculated" description="Tracking error rate e' = r' - theta'">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="controller.s" valueReference="134" causality="output" variability="continuous" initial="calculated" description="Sliding variable s = c e + e' (eq. 5)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="controller.f_hat" valueReference="135" causality="output" variability="continuous" initial="calculated" description="Observer estimate of the lumped disturbance f (eq. 10)">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="controller.x_hat" valueReference="136" causality="output" variability="continuous" initial="calculated" description="Observer estimate of e' (eq. 11)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="controller.c" valueReference="137" causality="parameter" variability="tunable" initial="exact" description="Slope of the sliding surface (c &gt; 0)">
      <Real unit="1/s" start="2.5"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="controller.k_f" valueReference="138" causality="parameter" variability="tunable" initial="exact" description="Switching gain of the sgn(s) term (k_f &gt;= 0), also of the saturation, tanh and exponential laws; the sliding condition needs k_f &gt; |f - f_hat|">
      <Real unit="rad/s2" start="0.25"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="controller.k1" valueReference="139" causality="parameter" variability="fixed" initial="exact" description="Observer gain k1 (k1 &gt; 0); observer error poles are the roots of s^2 + k2 s + k1">
      <Real unit="1/s2" start="1200"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="controller.k2" valueReference="140" causality="parameter" variability="fixed" initial="exact" description="Observer gain k2 (k2 &gt; 0)">
      <Real unit="1/s" start="250"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="controller.use_observer" valueReference="141" causality="parameter" variability="tunable" initial="exact" description="Feed the observer estimate f_hat into the law (false reproduces the controller without observer; the observer still runs)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="controller.a1" valueReference="142" causality="parameter" variability="fixed" initial="exact" description="Nominal input gain a of mode 1 (a &gt; 0)">
      <Real unit="rad/(N.m.s2)" start="6"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="controller.a2" valueReference="143" causality="parameter" variability="fixed" initial="exact" description="Nominal input gain a of mode 2 (a &gt; 0)">
      <Real unit="rad/(N.m.s2)" start="8"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="controller.b1" valueReference="144" causality="parameter" variability="fixed" initial="exact" description="Nominal damping b of mode 1">
      <Real unit="1/s" min="0" start="12"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="controller.b2" valueReference="145" causality="parameter" variability="fixed" initial="exact" description="Nominal damping b of mode 2">
      <Real unit="1/s" min="0" start="15"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="controller.f_hat_start" valueReference="146" causality="parameter" variability="fixed" initial="exact" description="Initial observer estimate of f">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="controller.x_hat_start" valueReference="147" causality="parameter" variability="fixed" initial="exact" description="Initial observer estimate of e'">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="controller.internal_reference" valueReference="148" causality="parameter" variability="fixed" initial="exact" description="Use the internal reference r = r_amplitude sin(r_frequency t + r_phase) instead of the inputs r, r_dot, r_ddot">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="controller.r_amplitude" valueReference="149" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the internal reference">
      <Real unit="rad" start="1"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="controller.r_frequency" valueReference="150" causality="parameter" variability="fixed" initial="exact" description="Angular frequency of the internal reference">
      <Real unit="rad/s" start="1"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="controller.r_phase" valueReference="151" causality="parameter" variability="fixed" initial="exact" description="Phase of the internal reference">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="controller.reaching_law" valueReference="152" causality="parameter" variability="fixed" initial="exact" description="The reaching term R(s) of the law">
      <Enumeration declaredType="ReachingLaw" start="1"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="controller.phi" valueReference="153" causality="parameter" variability="tunable" initial="exact" description="Boundary layer of the saturation and tanh laws (phi &gt; 0)">
      <Real unit="rad/s" start="0.05"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="controller.q" valueReference="154" causality="parameter" variability="tunable" initial="exact" description="Proportional rate of the exponential law (q &gt;= 0)">
      <Real unit="1/s" start="0"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="controller.st_alpha" valueReference="155" causality="parameter" variability="tunable" initial="exact" description="Super-twisting gain alpha of alpha sqrt(|s|) sgn(s) (&gt;= 0)">
      <Real unit="rad^0.5/s^1.5" start="1.5"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="controller.st_beta" valueReference="156" causality="parameter" variability="tunable" initial="exact" description="Super-twisting gain beta of v' = beta sgn(s) (&gt;= 0), integrated over each step as v_(k+1) = v_k + h beta sgn(s_k); for |df/dt| &lt;= L the usual sufficient condition is beta &gt; L and st_alpha &gt; 1.5 sqrt(L), not enforced">
      <Real unit="rad/s3" start="1.1"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="controller.u_min" valueReference="157" causality="parameter" variability="tunable" initial="exact" description="Lowest torque the actuator applies (u_min &lt;= u_max; the default is no limit)">
      <Real unit="N.m" start="-1.7976931348623157e308"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="controller.u_max" valueReference="158" causality="parameter" variability="tunable" initial="exact" description="Highest torque the actuator applies (the default is no limit)">
      <Real unit="N.m" start="1.7976931348623157e308"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="controller.du_max" valueReference="159" causality="parameter" variability="tunable" initial="exact" description="Largest rate of change of the applied torque between communication points (du_max &gt; 0; the default is no limit)">
      <Real unit="N.m/s" start="1.7976931348623157e308"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="controller.observer_init" valueReference="160" causality="parameter" variability="fixed" initial="exact" description="Where the observer's x_hat starts">
      <Enumeration declaredType="ObserverInit" start="1"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="controller.observer_mode" valueReference="161" causality="parameter" variability="fixed" initial="exact" description="One observer, or one per mode">
      <Enumeration declaredType="ObserverMode" start="1"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="controller.u_demand" valueReference="162" causality="output" variability="continuous" initial="calculated" description="The torque the law demands, before the actuator's rate and range limits">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="controller.u_saturated" valueReference="163" causality="output" variability="discrete" initial="calculated" description="Whether a limit holds the applied u away from u_demand">
      <Boolean/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="controller.monitor_start" valueReference="164" causality="parameter" variability="fixed" initial="exact" description="Settle time of the tracking measures e_rms, e_abs_max and u_variation_per_s: they count the samples from this time on (monitor_start &gt;= 0)">
      <Real unit="s" min="0" start="2.0"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="controller.e_rms" valueReference="165" causality="output" variability="continuous" initial="calculated" description="Rms of e over the controller's samples from monitor_start to now, this point included (0 before monitor_start)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="controller.e_abs_max" valueReference="166" causality="output" variability="continuous" initial="calculated" description="Largest |e| over the controller's samples from monitor_start to now, this point included (0 before monitor_start)">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="controller.u_variation_per_s" valueReference="167" causality="output" variability="continuous" initial="calculated" description="Total variation of the applied u over consecutive samples from monitor_start to now, divided by the time since monitor_start: the chattering index (0 until then)">
      <Real unit="N.m/s"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="controller.n_modes" valueReference="168" causality="parameter" variability="fixed" initial="exact" description="Number of modes (1 to 8) of the plant: sigma ranges over 1..n_modes">
      <Integer start="2" min="1" max="8"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="controller.a3" valueReference="169" causality="parameter" variability="fixed" initial="exact" description="Nominal input gain a of mode 3 (a &gt; 0)">
      <Real unit="rad/(N.m.s2)" start="5"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="controller.a4" valueReference="170" causality="parameter" variability="fixed" initial="exact" description="Nominal input gain a of mode 4 (a &gt; 0)">
      <Real unit="rad/(N.m.s2)" start="10"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="controller.a5" valueReference="171" causality="parameter" variability="fixed" initial="exact" description="Nominal input gain a of mode 5 (a &gt; 0)">
      <Real unit="rad/(N.m.s2)" start="4"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="controller.a6" valueReference="172" causality="parameter" variability="fixed" initial="exact" description="Nominal input gain a of mode 6 (a &gt; 0)">
      <Real unit="rad/(N.m.s2)" start="12.5"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="controller.a7" valueReference="173" causality="parameter" variability="fixed" initial="exact" description="Nominal input gain a of mode 7 (a &gt; 0)">
      <Real unit="rad/(N.m.s2)" start="6.25"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="controller.a8" valueReference="174" causality="parameter" variability="fixed" initial="exact" description="Nominal input gain a of mode 8 (a &gt; 0)">
      <Real unit="rad/(N.m.s2)" start="2.5"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="controller.b3" valueReference="175" causality="parameter" variability="fixed" initial="exact" description="Nominal damping b of mode 3">
      <Real unit="1/s" min="0" start="10"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="controller.b4" valueReference="176" causality="parameter" variability="fixed" initial="exact" description="Nominal damping b of mode 4">
      <Real unit="1/s" min="0" start="18"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="controller.b5" valueReference="177" causality="parameter" variability="fixed" initial="exact" description="Nominal damping b of mode 5">
      <Real unit="1/s" min="0" start="9"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="controller.b6" valueReference="178" causality="parameter" variability="fixed" initial="exact" description="Nominal damping b of mode 6">
      <Real unit="1/s" min="0" start="20"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="controller.b7" valueReference="179" causality="parameter" variability="fixed" initial="exact" description="Nominal damping b of mode 7">
      <Real unit="1/s" min="0" start="12.5"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="controller.b8" valueReference="180" causality="parameter" variability="fixed" initial="exact" description="Nominal damping b of mode 8">
      <Real unit="1/s" min="0" start="6"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies="3"/>
      <Unknown index="7" dependencies="3 129 130 131"/>
      <Unknown index="132" dependencies="3 129 130 131"/>
      <Unknown index="133" dependencies="129"/>
      <Unknown index="134" dependencies="130"/>
      <Unknown index="135" dependencies="129 130"/>
      <Unknown index="136" dependencies="3"/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="163" dependencies="3 129 130 131"/>
      <Unknown index="164" dependencies="3 129 130 131"/>
      <Unknown index="166" dependencies="129"/>
      <Unknown index="167" dependencies="129"/>
      <Unknown index="168" dependencies="3 129 130 131"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4" dependencies="17"/>
      <Unknown index="5" dependencies="18"/>
      <Unknown index="6" dependencies="3 19 20 25"/>
      <Unknown index="7" dependencies="3 12 13 14 15 16 17 18 19 20 25 27 40 41 42 43 44 45 46 47 48 49 50 51 52 53 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 138 139 142 143 144 145 146 147 149 150 151 152 153 154 155 156 158 159 170 171 172 173 174 175 176 177 178 179 180 181"/>
      <Unknown index="132" dependencies="3 17 18 19 20 25 129 130 131 138 139 142 143 144 145 146 147 149 150 151 152 153 154 155 156 158 159 170 171 172 173 174 175 176 177 178 179 180 181"/>
      <Unknown index="133" dependencies="17 129 149 150 151 152"/>
      <Unknown index="134" dependencies="18 130 149 150 151 152"/>
      <Unknown index="135" dependencies="17 18 129 130 138 149 150 151 152"/>
      <Unknown index="136" dependencies="147"/>
      <Unknown index="137" dependencies="148"/>
      <Unknown index="163" dependencies="3 17 18 19 20 25 129 130 131 138 139 142 143 144 145 146 147 149 150 151 152 153 154 155 156 170 171 172 173 174 175 176 177 178 179 180 181"/>
      <Unknown index="164" dependencies="3 17 18 19 20 25 129 130 131 138 139 142 143 144 145 146 147 149 150 151 152 153 154 155 156 158 159 170 171 172 173 174 175 176 177 178 179 180 181"/>
      <Unknown index="166" dependencies="17 129 149 150 151 152 165"/>
      <Unknown index="167" dependencies="17 129 149 150 151 152 165"/>
      <Unknown index="168" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
