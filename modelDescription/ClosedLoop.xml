<?xml version="1.0" encoding="UTF-8"?>
<!-- Composed by the packager (fmu-package compose) from ClosedLoop.toml and the components' descriptions. Do not edit. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="ClosedLoop"
  guid="{6106ab6d-d603-10a5-6ef0-9ca48a237a0e}"
  description="SwitchedManipulator and SmcDoController in one FMU, coupled Gauss-Seidel at every internal step: the paper's closed loop (defaults: with observer, periodic switching tau_D = 2 s)"
  author="smc-fmu contributors"
  version="0.1.0"
  generationTool="fmu-package compose"
  variableNamingConvention="structured"
  numberOfEventIndicators="1">

  <ModelExchange
    modelIdentifier="ClosedLoop"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>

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
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="rad/(N.m.s2)"><BaseUnit kg="-1" m="-2" rad="1"/></Unit>
    <Unit name="1"/>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="1/s2"><BaseUnit s="-2"/></Unit>
    <Unit name="N.m/s"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="rad/s3"><BaseUnit s="-3" rad="1"/></Unit>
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
    <SimpleType name="FrictionModel" description="How the physical model's Coulomb friction acts at rest">
      <Enumeration>
        <Item name="smooth" value="1" description="F_c tanh(theta'/v_s): smooth through rest, where the joint creeps under a torque below F_c"/>
        <Item name="stick_slip" value="2" description="F_c sgn(theta') while sliding; stuck at theta' = 0 while the torque to hold stays within the static friction F_s_i, with breakaway and sticking as state events"/>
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
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="fixed_step" valueReference="1" description="Longest internal step (fixed_step &gt; 0): a communication step h is done in ceil(h / fixed_step) equal steps, each a Gauss-Seidel exchange followed by a step of the components" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-60" start="0.001"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="plant.mode_in" valueReference="2" description="Commanded mode (1 to n_modes), used only when switching_law = external" causality="input" variability="discrete">
      <Integer min="1" max="8" start="1"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="plant.theta" valueReference="3" description="Joint angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="plant.omega" valueReference="4" description="Joint angular velocity theta'" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="plant.sigma" valueReference="5" description="Active mode (1 to n_modes)" causality="output" variability="discrete" initial="calculated">
      <Integer min="1" max="8"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="plant.f" valueReference="6" description="Lumped disturbance of the active mode: f_i(t) = f_offset_i + f_amplitude_i sin(f_frequency t) in the lumped model, the f of eq. (4) from the physics in the physical one (then it depends on u through theta'')" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="plant.a1" valueReference="7" description="Input gain a = 1/I of mode 1 (a &gt; 0; lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m.s2)" start="6"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="plant.a2" valueReference="8" description="Input gain a = 1/I of mode 2 (a &gt; 0; lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m.s2)" start="8"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="plant.b1" valueReference="9" description="Viscous damping b = d/I of mode 1 (b &gt;= 0; lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="12"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="plant.b2" valueReference="10" description="Viscous damping b = d/I of mode 2 (b &gt;= 0; lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="15"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="plant.f_offset1" valueReference="11" description="Constant part of the disturbance of mode 1 (lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="3"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="plant.f_offset2" valueReference="12" description="Constant part of the disturbance of mode 2 (lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="2"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="plant.f_amplitude1" valueReference="13" description="Amplitude of the sinusoidal part of the disturbance of mode 1 (lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0.3"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="plant.f_amplitude2" valueReference="14" description="Amplitude of the sinusoidal part of the disturbance of mode 2 (lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0.2"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="plant.f_frequency" valueReference="15" description="Angular frequency of the sinusoidal part of the disturbance, the same in every mode (lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="plant.theta_start" valueReference="16" description="Initial joint angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="plant.omega_start" valueReference="17" description="Initial joint angular velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="plant.mode_start" valueReference="18" description="Mode active at the start time (periodic and random laws; 1 to n_modes)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="1"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="plant.switching_law" valueReference="19" description="How sigma(t) is chosen: periodic, random or external" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SwitchingLaw" start="1"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="plant.tau_D" valueReference="20" description="Dwell time of the periodic law (tau_D &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-60" start="2"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="plant.tau_a" valueReference="21" description="Average dwell time of the random law (tau_a &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-60" start="0.5"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="plant.N0" valueReference="22" description="Chatter bound of the random law: N(t0, t) &lt;= N0 + (t - t0)/tau_a on every interval" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="2"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="plant.seed" valueReference="23" description="Seed of the random law; the same seed gives the same switching instants" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="plant.switching_law_code" valueReference="24" description="switching_law as a plain Integer, for tools that do not read Enumerations: 0 = as switching_law says (default), 1 = periodic, 2 = random, 3 = external; any other value overrides switching_law" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="plant.n_modes" valueReference="25" description="Number of modes (1 to 8): sigma, mode_in and mode_start range over 1..n_modes; modes above n_modes are unused" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="2"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="plant.plant_model" valueReference="26" description="Which equations the modes follow: lumped (eq. 3 with f_i(t)) or physical (eq. 1)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="PlantModel" start="1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="plant.a3" valueReference="27" description="Input gain a = 1/I of mode 3 (a &gt; 0; lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m.s2)" start="5"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="plant.a4" valueReference="28" description="Input gain a = 1/I of mode 4 (a &gt; 0; lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m.s2)" start="10"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="plant.a5" valueReference="29" description="Input gain a = 1/I of mode 5 (a &gt; 0; lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m.s2)" start="4"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="plant.a6" valueReference="30" description="Input gain a = 1/I of mode 6 (a &gt; 0; lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m.s2)" start="12.5"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="plant.a7" valueReference="31" description="Input gain a = 1/I of mode 7 (a &gt; 0; lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m.s2)" start="6.25"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="plant.a8" valueReference="32" description="Input gain a = 1/I of mode 8 (a &gt; 0; lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m.s2)" start="2.5"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="plant.b3" valueReference="33" description="Viscous damping b = d/I of mode 3 (b &gt;= 0; lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="10"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="plant.b4" valueReference="34" description="Viscous damping b = d/I of mode 4 (b &gt;= 0; lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="18"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="plant.b5" valueReference="35" description="Viscous damping b = d/I of mode 5 (b &gt;= 0; lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="9"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="plant.b6" valueReference="36" description="Viscous damping b = d/I of mode 6 (b &gt;= 0; lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="20"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="plant.b7" valueReference="37" description="Viscous damping b = d/I of mode 7 (b &gt;= 0; lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="12.5"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="plant.b8" valueReference="38" description="Viscous damping b = d/I of mode 8 (b &gt;= 0; lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="6"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="plant.f_offset3" valueReference="39" description="Constant part of the disturbance of mode 3 (lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="3.5"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="plant.f_offset4" valueReference="40" description="Constant part of the disturbance of mode 4 (lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="1.5"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="plant.f_offset5" valueReference="41" description="Constant part of the disturbance of mode 5 (lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="4"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="plant.f_offset6" valueReference="42" description="Constant part of the disturbance of mode 6 (lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="1.2"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="plant.f_offset7" valueReference="43" description="Constant part of the disturbance of mode 7 (lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="2.8"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="plant.f_offset8" valueReference="44" description="Constant part of the disturbance of mode 8 (lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="5"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="plant.f_amplitude3" valueReference="45" description="Amplitude of the sinusoidal part of the disturbance of mode 3 (lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0.35"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="plant.f_amplitude4" valueReference="46" description="Amplitude of the sinusoidal part of the disturbance of mode 4 (lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0.15"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="plant.f_amplitude5" valueReference="47" description="Amplitude of the sinusoidal part of the disturbance of mode 5 (lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0.4"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="plant.f_amplitude6" valueReference="48" description="Amplitude of the sinusoidal part of the disturbance of mode 6 (lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0.12"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="plant.f_amplitude7" valueReference="49" description="Amplitude of the sinusoidal part of the disturbance of mode 7 (lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0.28"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="plant.f_amplitude8" valueReference="50" description="Amplitude of the sinusoidal part of the disturbance of mode 8 (lumped model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0.5"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="plant.g" valueReference="51" description="Gravitational acceleration of the physical model (eq. 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="plant.v_s" valueReference="52" description="Velocity over which the Coulomb friction F_c tanh(theta'/v_s) changes sign (v_s &gt; 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.01"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="plant.rtol" valueReference="53" description="Relative tolerance of the physical model's integrator (Dormand-Prince 5(4), error-controlled; 2.2e-14 &lt;= rtol &lt; 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-10"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="plant.atol" valueReference="54" description="Absolute tolerance of the physical model's integrator, the same number for theta in rad and theta' in rad/s (0 &lt; atol &lt; 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="1e-12"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="plant.I1" valueReference="55" description="Nominal moment of inertia I of mode 1 (I &gt; 0; physical model; the controller's a = 1/I)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.16666666666666666"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="plant.I2" valueReference="56" description="Nominal moment of inertia I of mode 2 (I &gt; 0; physical model; the controller's a = 1/I)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.125"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="plant.I3" valueReference="57" description="Nominal moment of inertia I of mode 3 (I &gt; 0; physical model; the controller's a = 1/I)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.2"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="plant.I4" valueReference="58" description="Nominal moment of inertia I of mode 4 (I &gt; 0; physical model; the controller's a = 1/I)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.1"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="plant.I5" valueReference="59" description="Nominal moment of inertia I of mode 5 (I &gt; 0; physical model; the controller's a = 1/I)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.25"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="plant.I6" valueReference="60" description="Nominal moment of inertia I of mode 6 (I &gt; 0; physical model; the controller's a = 1/I)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.08"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="plant.I7" valueReference="61" description="Nominal moment of inertia I of mode 7 (I &gt; 0; physical model; the controller's a = 1/I)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.16"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="plant.I8" valueReference="62" description="Nominal moment of inertia I of mode 8 (I &gt; 0; physical model; the controller's a = 1/I)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.4"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="plant.dI1" valueReference="63" description="Inertia error dI of mode 1: the true inertia is I + dI (I + dI &gt; 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.016666666666666666"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="plant.dI2" valueReference="64" description="Inertia error dI of mode 2: the true inertia is I + dI (I + dI &gt; 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0125"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="plant.dI3" valueReference="65" description="Inertia error dI of mode 3: the true inertia is I + dI (I + dI &gt; 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.02"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="plant.dI4" valueReference="66" description="Inertia error dI of mode 4: the true inertia is I + dI (I + dI &gt; 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.01"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="plant.dI5" valueReference="67" description="Inertia error dI of mode 5: the true inertia is I + dI (I + dI &gt; 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.025"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="plant.dI6" valueReference="68" description="Inertia error dI of mode 6: the true inertia is I + dI (I + dI &gt; 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.008"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="plant.dI7" valueReference="69" description="Inertia error dI of mode 7: the true inertia is I + dI (I + dI &gt; 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.016"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="plant.dI8" valueReference="70" description="Inertia error dI of mode 8: the true inertia is I + dI (I + dI &gt; 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.04"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="plant.d1" valueReference="71" description="Nominal viscous friction coefficient d of mode 1 (d &gt;= 0; physical model; the controller's b = d/I)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="2"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="plant.d2" valueReference="72" description="Nominal viscous friction coefficient d of mode 2 (d &gt;= 0; physical model; the controller's b = d/I)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="1.875"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="plant.d3" valueReference="73" description="Nominal viscous friction coefficient d of mode 3 (d &gt;= 0; physical model; the controller's b = d/I)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="2"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="plant.d4" valueReference="74" description="Nominal viscous friction coefficient d of mode 4 (d &gt;= 0; physical model; the controller's b = d/I)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="1.8"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="plant.d5" valueReference="75" description="Nominal viscous friction coefficient d of mode 5 (d &gt;= 0; physical model; the controller's b = d/I)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="2.25"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="plant.d6" valueReference="76" description="Nominal viscous friction coefficient d of mode 6 (d &gt;= 0; physical model; the controller's b = d/I)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="1.6"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="plant.d7" valueReference="77" description="Nominal viscous friction coefficient d of mode 7 (d &gt;= 0; physical model; the controller's b = d/I)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="2"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="plant.d8" valueReference="78" description="Nominal viscous friction coefficient d of mode 8 (d &gt;= 0; physical model; the controller's b = d/I)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="2.4"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="plant.dd1" valueReference="79" description="Error dd of the viscous friction coefficient of mode 1 (physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="plant.dd2" valueReference="80" description="Error dd of the viscous friction coefficient of mode 2 (physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.1875"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="plant.dd3" valueReference="81" description="Error dd of the viscous friction coefficient of mode 3 (physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="plant.dd4" valueReference="82" description="Error dd of the viscous friction coefficient of mode 4 (physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.18"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="plant.dd5" valueReference="83" description="Error dd of the viscous friction coefficient of mode 5 (physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.225"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="plant.dd6" valueReference="84" description="Error dd of the viscous friction coefficient of mode 6 (physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.16"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="plant.dd7" valueReference="85" description="Error dd of the viscous friction coefficient of mode 7 (physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="plant.dd8" valueReference="86" description="Error dd of the viscous friction coefficient of mode 8 (physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.24"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="plant.delta0_1" valueReference="87" description="Elastic coefficient delta0 of mode 1 (physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="plant.delta0_2" valueReference="88" description="Elastic coefficient delta0 of mode 2 (physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="plant.delta0_3" valueReference="89" description="Elastic coefficient delta0 of mode 3 (physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="plant.delta0_4" valueReference="90" description="Elastic coefficient delta0 of mode 4 (physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="plant.delta0_5" valueReference="91" description="Elastic coefficient delta0 of mode 5 (physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="plant.delta0_6" valueReference="92" description="Elastic coefficient delta0 of mode 6 (physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="plant.delta0_7" valueReference="93" description="Elastic coefficient delta0 of mode 7 (physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="plant.delta0_8" valueReference="94" description="Elastic coefficient delta0 of mode 8 (physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="plant.m1" valueReference="95" description="Link mass m of mode 1 (m &gt;= 0; physical model; the defaults give I = 4/3 m l^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.5"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="plant.m2" valueReference="96" description="Link mass m of mode 2 (m &gt;= 0; physical model; the defaults give I = 4/3 m l^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.375"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="plant.m3" valueReference="97" description="Link mass m of mode 3 (m &gt;= 0; physical model; the defaults give I = 4/3 m l^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.6"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="plant.m4" valueReference="98" description="Link mass m of mode 4 (m &gt;= 0; physical model; the defaults give I = 4/3 m l^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.3"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="plant.m5" valueReference="99" description="Link mass m of mode 5 (m &gt;= 0; physical model; the defaults give I = 4/3 m l^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.75"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="plant.m6" valueReference="100" description="Link mass m of mode 6 (m &gt;= 0; physical model; the defaults give I = 4/3 m l^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.24"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="plant.m7" valueReference="101" description="Link mass m of mode 7 (m &gt;= 0; physical model; the defaults give I = 4/3 m l^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0.48"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="plant.m8" valueReference="102" description="Link mass m of mode 8 (m &gt;= 0; physical model; the defaults give I = 4/3 m l^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="1.2"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="plant.l1" valueReference="103" description="Distance l from the joint to the centre of mass of mode 1 (l &gt; 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="plant.l2" valueReference="104" description="Distance l from the joint to the centre of mass of mode 2 (l &gt; 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="plant.l3" valueReference="105" description="Distance l from the joint to the centre of mass of mode 3 (l &gt; 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="plant.l4" valueReference="106" description="Distance l from the joint to the centre of mass of mode 4 (l &gt; 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="plant.l5" valueReference="107" description="Distance l from the joint to the centre of mass of mode 5 (l &gt; 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="plant.l6" valueReference="108" description="Distance l from the joint to the centre of mass of mode 6 (l &gt; 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="plant.l7" valueReference="109" description="Distance l from the joint to the centre of mass of mode 7 (l &gt; 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="plant.l8" valueReference="110" description="Distance l from the joint to the centre of mass of mode 8 (l &gt; 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="plant.F_v1" valueReference="111" description="Viscous part F_v of the friction f_c of mode 1 (F_v &gt;= 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="plant.F_v2" valueReference="112" description="Viscous part F_v of the friction f_c of mode 2 (F_v &gt;= 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="plant.F_v3" valueReference="113" description="Viscous part F_v of the friction f_c of mode 3 (F_v &gt;= 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="plant.F_v4" valueReference="114" description="Viscous part F_v of the friction f_c of mode 4 (F_v &gt;= 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="plant.F_v5" valueReference="115" description="Viscous part F_v of the friction f_c of mode 5 (F_v &gt;= 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="plant.F_v6" valueReference="116" description="Viscous part F_v of the friction f_c of mode 6 (F_v &gt;= 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="plant.F_v7" valueReference="117" description="Viscous part F_v of the friction f_c of mode 7 (F_v &gt;= 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="plant.F_v8" valueReference="118" description="Viscous part F_v of the friction f_c of mode 8 (F_v &gt;= 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="plant.F_c1" valueReference="119" description="Coulomb part F_c of the friction f_c of mode 1 (F_c &gt;= 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="plant.F_c2" valueReference="120" description="Coulomb part F_c of the friction f_c of mode 2 (F_c &gt;= 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="plant.F_c3" valueReference="121" description="Coulomb part F_c of the friction f_c of mode 3 (F_c &gt;= 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="plant.F_c4" valueReference="122" description="Coulomb part F_c of the friction f_c of mode 4 (F_c &gt;= 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="plant.F_c5" valueReference="123" description="Coulomb part F_c of the friction f_c of mode 5 (F_c &gt;= 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="plant.F_c6" valueReference="124" description="Coulomb part F_c of the friction f_c of mode 6 (F_c &gt;= 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="plant.F_c7" valueReference="125" description="Coulomb part F_c of the friction f_c of mode 7 (F_c &gt;= 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="plant.F_c8" valueReference="126" description="Coulomb part F_c of the friction f_c of mode 8 (F_c &gt;= 0; physical model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="plant.plant_model_code" valueReference="127" description="plant_model as a plain Integer, for tools that do not read Enumerations: 0 = as plant_model says (default), 1 = lumped, 2 = physical; any other value overrides plant_model" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="plant.friction_model" valueReference="128" description="The physical model's friction: smooth (F_c tanh(theta'/v_s), the default) or stick_slip (static friction F_s_i at rest); the lumped model has none" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="FrictionModel" start="1"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="plant.F_s1" valueReference="129" description="Static friction F_s of mode 1: the largest torque friction holds at rest (F_s &gt;= F_c; stick_slip only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="plant.F_s2" valueReference="130" description="Static friction F_s of mode 2: the largest torque friction holds at rest (F_s &gt;= F_c; stick_slip only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="plant.F_s3" valueReference="131" description="Static friction F_s of mode 3: the largest torque friction holds at rest (F_s &gt;= F_c; stick_slip only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="plant.F_s4" valueReference="132" description="Static friction F_s of mode 4: the largest torque friction holds at rest (F_s &gt;= F_c; stick_slip only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="plant.F_s5" valueReference="133" description="Static friction F_s of mode 5: the largest torque friction holds at rest (F_s &gt;= F_c; stick_slip only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="plant.F_s6" valueReference="134" description="Static friction F_s of mode 6: the largest torque friction holds at rest (F_s &gt;= F_c; stick_slip only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="plant.F_s7" valueReference="135" description="Static friction F_s of mode 7: the largest torque friction holds at rest (F_s &gt;= F_c; stick_slip only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="plant.F_s8" valueReference="136" description="Static friction F_s of mode 8: the largest torque friction holds at rest (F_s &gt;= F_c; stick_slip only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="controller.r" valueReference="137" description="Reference angle, used only when internal_reference = false" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="controller.r_dot" valueReference="138" description="First derivative of the reference, used only when internal_reference = false" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="controller.r_ddot" valueReference="139" description="Second derivative of the reference, used only when internal_reference = false" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="controller.u" valueReference="140" description="Control torque of the sliding-mode law (eq. 6), direct feedthrough of the inputs" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="controller.e" valueReference="141" description="Tracking error e = r - theta" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="controller.e_dot" valueReference="142" description="Tracking error rate e' = r' - theta'" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="controller.s" valueReference="143" description="Sliding variable s = c e + e' (eq. 5)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="controller.f_hat" valueReference="144" description="Observer estimate of the lumped disturbance f (eq. 10)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="controller.x_hat" valueReference="145" description="Observer estimate of e' (eq. 11)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="controller.c" valueReference="146" description="Slope of the sliding surface (c &gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="1e-60" start="2.5"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="controller.k_f" valueReference="147" description="Switching gain of the sgn(s) term (k_f &gt;= 0), also of the saturation, tanh and exponential laws; the sliding condition needs k_f &gt; |f - f_hat|" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s2" min="0" start="0.25"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="controller.k1" valueReference="148" description="Observer gain k1 (k1 &gt; 0); observer error poles are the roots of s^2 + k2 s + k1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-60" start="1200"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="controller.k2" valueReference="149" description="Observer gain k2 (k2 &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-60" start="250"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="controller.use_observer" valueReference="150" description="Feed the observer estimate f_hat into the law (false reproduces the controller without observer; the observer still runs)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="controller.a1" valueReference="151" description="Nominal input gain a of mode 1 (a &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m.s2)" start="6"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="controller.a2" valueReference="152" description="Nominal input gain a of mode 2 (a &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m.s2)" start="8"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="controller.b1" valueReference="153" description="Nominal damping b of mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="12"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="controller.b2" valueReference="154" description="Nominal damping b of mode 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="15"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="controller.f_hat_start" valueReference="155" description="Initial observer estimate of f" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="controller.x_hat_start" valueReference="156" description="Initial observer estimate of e'" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="controller.internal_reference" valueReference="157" description="Use the internal reference r = r_amplitude sin(r_frequency t + r_phase) instead of the inputs r, r_dot, r_ddot" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="controller.r_amplitude" valueReference="158" description="Amplitude of the internal reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="1"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="controller.r_frequency" valueReference="159" description="Angular frequency of the internal reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="1"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="controller.r_phase" valueReference="160" description="Phase of the internal reference" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="controller.reaching_law" valueReference="161" description="The reaching term R(s) of the law" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ReachingLaw" start="1"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="controller.phi" valueReference="162" description="Boundary layer of the saturation and tanh laws (phi &gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" min="1e-60" start="0.05"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="controller.q" valueReference="163" description="Proportional rate of the exponential law (q &gt;= 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0" start="0"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="controller.st_alpha" valueReference="164" description="Super-twisting gain alpha of alpha sqrt(|s|) sgn(s) (&gt;= 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad^0.5/s^1.5" min="0" start="1.5"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="controller.st_beta" valueReference="165" description="Super-twisting gain beta of v' = beta sgn(s) (&gt;= 0), integrated over each step as v_(k+1) = v_k + h beta sgn(s_k); for |df/dt| &lt;= L the usual sufficient condition is beta &gt; L and st_alpha &gt; 1.5 sqrt(L), not enforced" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s3" min="0" start="1.1"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="controller.u_min" valueReference="166" description="Lowest torque the actuator applies (u_min &lt;= u_max; the default is no limit)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="-1.7976931348623157e308"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="controller.u_max" valueReference="167" description="Highest torque the actuator applies (the default is no limit)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="1.7976931348623157e308"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="controller.du_max" valueReference="168" description="Largest rate of change of the applied torque between communication points (du_max &gt; 0; the default is no limit)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/s" min="1e-60" start="1.7976931348623157e308"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="controller.observer_init" valueReference="169" description="Where the observer's x_hat starts" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ObserverInit" start="1"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="controller.observer_mode" valueReference="170" description="One observer, or one per mode" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ObserverMode" start="1"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="controller.u_demand" valueReference="171" description="The torque the law demands, before the actuator's rate and range limits" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="controller.u_saturated" valueReference="172" description="Whether a limit holds the applied u away from u_demand" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="controller.monitor_start" valueReference="173" description="Settle time of the tracking measures e_rms, e_abs_max and u_variation_per_s: they count the samples from this time on (monitor_start &gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="2.0"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="controller.e_rms" valueReference="174" description="Rms of e over the controller's samples from monitor_start to now, this point included (0 before monitor_start)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="controller.e_abs_max" valueReference="175" description="Largest |e| over the controller's samples from monitor_start to now, this point included (0 before monitor_start)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="controller.u_variation_per_s" valueReference="176" description="Total variation of the applied u over consecutive samples from monitor_start to now, divided by the time since monitor_start: the chattering index (0 until then)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m/s"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="controller.n_modes" valueReference="177" description="Number of modes (1 to 8) of the plant: sigma ranges over 1..n_modes" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="2"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="controller.a3" valueReference="178" description="Nominal input gain a of mode 3 (a &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m.s2)" start="5"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="controller.a4" valueReference="179" description="Nominal input gain a of mode 4 (a &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m.s2)" start="10"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="controller.a5" valueReference="180" description="Nominal input gain a of mode 5 (a &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m.s2)" start="4"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="controller.a6" valueReference="181" description="Nominal input gain a of mode 6 (a &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m.s2)" start="12.5"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="controller.a7" valueReference="182" description="Nominal input gain a of mode 7 (a &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m.s2)" start="6.25"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="controller.a8" valueReference="183" description="Nominal input gain a of mode 8 (a &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/(N.m.s2)" start="2.5"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="controller.b3" valueReference="184" description="Nominal damping b of mode 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="10"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="controller.b4" valueReference="185" description="Nominal damping b of mode 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="18"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="controller.b5" valueReference="186" description="Nominal damping b of mode 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="9"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="controller.b6" valueReference="187" description="Nominal damping b of mode 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="20"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="controller.b7" valueReference="188" description="Nominal damping b of mode 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="12.5"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="controller.b8" valueReference="189" description="Nominal damping b of mode 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0" start="6"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="controller.sample_period" valueReference="190" description="Model Exchange only: the controller samples its inputs and updates its outputs and states at the time events t0 + k sample_period (in co-simulation each communication point is a sample; sample_period &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-60" start="0.001"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="der(plant.theta)" valueReference="191" description="theta' = omega (Model Exchange's derivative of the state theta)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="4"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="der(plant.omega)" valueReference="192" description="theta'' of the active mode under the torque u (Model Exchange's derivative of the state omega)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="5"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="plant.event_indicator_friction" valueReference="193" description="Model Exchange's event indicator: theta' s while sliding in direction s (0 at a stop), F_s_i - |tau| while stuck (0 at breakaway), 1 when there is no stick-slip friction" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies="3"/>
      <Unknown index="7" dependencies="3 138 139 140"/>
      <Unknown index="141" dependencies="3 138 139 140"/>
      <Unknown index="142" dependencies="138"/>
      <Unknown index="143" dependencies="139"/>
      <Unknown index="144" dependencies="138 139"/>
      <Unknown index="145" dependencies="3"/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="172" dependencies="3 138 139 140"/>
      <Unknown index="173" dependencies="3 138 139 140"/>
      <Unknown index="175" dependencies="138"/>
      <Unknown index="176" dependencies="138"/>
      <Unknown index="177" dependencies="3 138 139 140"/>
    </Outputs>
    <Derivatives>
      <Unknown index="192" dependencies="5"/>
      <Unknown index="193" dependencies="3 4 5"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="4" dependencies="17"/>
      <Unknown index="5" dependencies="18"/>
      <Unknown index="6" dependencies="3 19 20 25"/>
      <Unknown index="7" dependencies="3 12 13 14 15 16 17 18 19 20 25 27 40 41 42 43 44 45 46 47 48 49 50 51 52 53 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 147 148 151 152 153 154 155 156 158 159 160 161 162 163 164 165 167 168 179 180 181 182 183 184 185 186 187 188 189 190"/>
      <Unknown index="141" dependencies="3 17 18 19 20 25 138 139 140 147 148 151 152 153 154 155 156 158 159 160 161 162 163 164 165 167 168 179 180 181 182 183 184 185 186 187 188 189 190"/>
      <Unknown index="142" dependencies="17 138 158 159 160 161"/>
      <Unknown index="143" dependencies="18 139 158 159 160 161"/>
      <Unknown index="144" dependencies="17 18 138 139 147 158 159 160 161"/>
      <Unknown index="145" dependencies="156"/>
      <Unknown index="146" dependencies="157"/>
      <Unknown index="172" dependencies="3 17 18 19 20 25 138 139 140 147 148 151 152 153 154 155 156 158 159 160 161 162 163 164 165 179 180 181 182 183 184 185 186 187 188 189 190"/>
      <Unknown index="173" dependencies="3 17 18 19 20 25 138 139 140 147 148 151 152 153 154 155 156 158 159 160 161 162 163 164 165 167 168 179 180 181 182 183 184 185 186 187 188 189 190"/>
      <Unknown index="175" dependencies="17 138 158 159 160 161 174"/>
      <Unknown index="176" dependencies="17 138 158 159 160 161 174"/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="192" dependencies="18"/>
      <Unknown index="193" dependencies="3 8 9 10 11 12 13 14 15 16 17 18 19 20 25 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 147 148 151 152 153 154 155 156 158 159 160 161 162 163 164 165 167 168 179 180 181 182 183 184 185 186 187 188 189 190"/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
