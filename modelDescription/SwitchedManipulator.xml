<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="SwitchedManipulator"
  guid="{9c106f44-1e30-b5ac-c0a3-2211b19eab9e}"
  description="Single-link robot joint as a switched plant of 1 to 8 modes, mode i chosen by a switching signal sigma(t): the lumped theta'' = -b_i theta' + a_i u - f_i(t) of eq. (3), or the manipulator of eq. (1)"
  author="smc-fmu contributors"
  version="0.1.0"
  generationTool="smc-fmu fmu-package"
  variableNamingConvention="flat"
  numberOfEventIndicators="1">

  <ModelExchange
    modelIdentifier="SwitchedManipulator"
    needsExecutionTool="false"
    completedIntegratorStepNotNeeded="true"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>

  <CoSimulation
    modelIdentifier="SwitchedManipulator"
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
    <ScalarVariable name="u" valueReference="1" causality="input" variability="continuous" description="Joint torque, held over each communication step">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="mode_in" valueReference="2" causality="input" variability="discrete" description="Commanded mode (1 to n_modes), used only when switching_law = external">
      <Integer start="1" min="1" max="8"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="theta" valueReference="3" causality="output" variability="continuous" initial="calculated" description="Joint angle">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="omega" valueReference="4" causality="output" variability="continuous" initial="calculated" description="Joint angular velocity theta'">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="sigma" valueReference="5" causality="output" variability="discrete" initial="calculated" description="Active mode (1 to n_modes)">
      <Integer min="1" max="8"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="f" valueReference="6" causality="output" variability="continuous" initial="calculated" description="Lumped disturbance of the active mode: f_i(t) = f_offset_i + f_amplitude_i sin(f_frequency t) in the lumped model, the f of eq. (4) from the physics in the physical one (then it depends on u through theta'')">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="a1" valueReference="7" causality="parameter" variability="fixed" initial="exact" description="Input gain a = 1/I of mode 1 (a > 0; lumped model)">
      <Real unit="rad/(N.m.s2)" start="6"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="a2" valueReference="8" causality="parameter" variability="fixed" initial="exact" description="Input gain a = 1/I of mode 2 (a > 0; lumped model)">
      <Real unit="rad/(N.m.s2)" start="8"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="b1" valueReference="9" causality="parameter" variability="fixed" initial="exact" description="Viscous damping b = d/I of mode 1 (b >= 0; lumped model)">
      <Real unit="1/s" start="12" min="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="b2" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="Viscous damping b = d/I of mode 2 (b >= 0; lumped model)">
      <Real unit="1/s" start="15" min="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="f_offset1" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="Constant part of the disturbance of mode 1 (lumped model)">
      <Real unit="rad/s2" start="3"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="f_offset2" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="Constant part of the disturbance of mode 2 (lumped model)">
      <Real unit="rad/s2" start="2"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="f_amplitude1" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the sinusoidal part of the disturbance of mode 1 (lumped model)">
      <Real unit="rad/s2" start="0.3"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="f_amplitude2" valueReference="14" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the sinusoidal part of the disturbance of mode 2 (lumped model)">
      <Real unit="rad/s2" start="0.2"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="f_frequency" valueReference="15" causality="parameter" variability="fixed" initial="exact" description="Angular frequency of the sinusoidal part of the disturbance, the same in every mode (lumped model)">
      <Real unit="rad/s" start="1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="theta_start" valueReference="16" causality="parameter" variability="fixed" initial="exact" description="Initial joint angle">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="omega_start" valueReference="17" causality="parameter" variability="fixed" initial="exact" description="Initial joint angular velocity">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="mode_start" valueReference="18" causality="parameter" variability="fixed" initial="exact" description="Mode active at the start time (periodic and random laws; 1 to n_modes)">
      <Integer start="1" min="1" max="8"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="switching_law" valueReference="19" causality="parameter" variability="fixed" initial="exact" description="How sigma(t) is chosen: periodic, random or external">
      <Enumeration declaredType="SwitchingLaw" start="1"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="tau_D" valueReference="20" causality="parameter" variability="fixed" initial="exact" description="Dwell time of the periodic law (tau_D > 0)">
      <Real unit="s" min="1e-60" start="2"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="tau_a" valueReference="21" causality="parameter" variability="fixed" initial="exact" description="Average dwell time of the random law (tau_a > 0)">
      <Real unit="s" min="1e-60" start="0.5"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="N0" valueReference="22" causality="parameter" variability="fixed" initial="exact" description="Chatter bound of the random law: N(t0, t) &lt;= N0 + (t - t0)/tau_a on every interval">
      <Integer start="2" min="1"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="seed" valueReference="23" causality="parameter" variability="fixed" initial="exact" description="Seed of the random law; the same seed gives the same switching instants">
      <Integer start="1"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="switching_law_code" valueReference="24" causality="parameter" variability="fixed" initial="exact" description="switching_law as a plain Integer, for tools that do not read Enumerations: 0 = as switching_law says (default), 1 = periodic, 2 = random, 3 = external; any other value overrides switching_law">
      <Integer start="0" min="0" max="3"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="n_modes" valueReference="25" causality="parameter" variability="fixed" initial="exact" description="Number of modes (1 to 8): sigma, mode_in and mode_start range over 1..n_modes; modes above n_modes are unused">
      <Integer start="2" min="1" max="8"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="plant_model" valueReference="26" causality="parameter" variability="fixed" initial="exact" description="Which equations the modes follow: lumped (eq. 3 with f_i(t)) or physical (eq. 1)">
      <Enumeration declaredType="PlantModel" start="1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="a3" valueReference="27" causality="parameter" variability="fixed" initial="exact" description="Input gain a = 1/I of mode 3 (a > 0; lumped model)">
      <Real unit="rad/(N.m.s2)" start="5"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="a4" valueReference="28" causality="parameter" variability="fixed" initial="exact" description="Input gain a = 1/I of mode 4 (a > 0; lumped model)">
      <Real unit="rad/(N.m.s2)" start="10"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="a5" valueReference="29" causality="parameter" variability="fixed" initial="exact" description="Input gain a = 1/I of mode 5 (a > 0; lumped model)">
      <Real unit="rad/(N.m.s2)" start="4"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="a6" valueReference="30" causality="parameter" variability="fixed" initial="exact" description="Input gain a = 1/I of mode 6 (a > 0; lumped model)">
      <Real unit="rad/(N.m.s2)" start="12.5"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="a7" valueReference="31" causality="parameter" variability="fixed" initial="exact" description="Input gain a = 1/I of mode 7 (a > 0; lumped model)">
      <Real unit="rad/(N.m.s2)" start="6.25"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="a8" valueReference="32" causality="parameter" variability="fixed" initial="exact" description="Input gain a = 1/I of mode 8 (a > 0; lumped model)">
      <Real unit="rad/(N.m.s2)" start="2.5"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="b3" valueReference="33" causality="parameter" variability="fixed" initial="exact" description="Viscous damping b = d/I of mode 3 (b >= 0; lumped model)">
      <Real unit="1/s" min="0" start="10"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="b4" valueReference="34" causality="parameter" variability="fixed" initial="exact" description="Viscous damping b = d/I of mode 4 (b >= 0; lumped model)">
      <Real unit="1/s" min="0" start="18"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="b5" valueReference="35" causality="parameter" variability="fixed" initial="exact" description="Viscous damping b = d/I of mode 5 (b >= 0; lumped model)">
      <Real unit="1/s" min="0" start="9"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="b6" valueReference="36" causality="parameter" variability="fixed" initial="exact" description="Viscous damping b = d/I of mode 6 (b >= 0; lumped model)">
      <Real unit="1/s" min="0" start="20"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="b7" valueReference="37" causality="parameter" variability="fixed" initial="exact" description="Viscous damping b = d/I of mode 7 (b >= 0; lumped model)">
      <Real unit="1/s" min="0" start="12.5"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="b8" valueReference="38" causality="parameter" variability="fixed" initial="exact" description="Viscous damping b = d/I of mode 8 (b >= 0; lumped model)">
      <Real unit="1/s" min="0" start="6"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="f_offset3" valueReference="39" causality="parameter" variability="fixed" initial="exact" description="Constant part of the disturbance of mode 3 (lumped model)">
      <Real unit="rad/s2" start="3.5"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="f_offset4" valueReference="40" causality="parameter" variability="fixed" initial="exact" description="Constant part of the disturbance of mode 4 (lumped model)">
      <Real unit="rad/s2" start="1.5"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="f_offset5" valueReference="41" causality="parameter" variability="fixed" initial="exact" description="Constant part of the disturbance of mode 5 (lumped model)">
      <Real unit="rad/s2" start="4"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="f_offset6" valueReference="42" causality="parameter" variability="fixed" initial="exact" description="Constant part of the disturbance of mode 6 (lumped model)">
      <Real unit="rad/s2" start="1.2"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="f_offset7" valueReference="43" causality="parameter" variability="fixed" initial="exact" description="Constant part of the disturbance of mode 7 (lumped model)">
      <Real unit="rad/s2" start="2.8"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="f_offset8" valueReference="44" causality="parameter" variability="fixed" initial="exact" description="Constant part of the disturbance of mode 8 (lumped model)">
      <Real unit="rad/s2" start="5"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="f_amplitude3" valueReference="45" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the sinusoidal part of the disturbance of mode 3 (lumped model)">
      <Real unit="rad/s2" start="0.35"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="f_amplitude4" valueReference="46" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the sinusoidal part of the disturbance of mode 4 (lumped model)">
      <Real unit="rad/s2" start="0.15"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="f_amplitude5" valueReference="47" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the sinusoidal part of the disturbance of mode 5 (lumped model)">
      <Real unit="rad/s2" start="0.4"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="f_amplitude6" valueReference="48" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the sinusoidal part of the disturbance of mode 6 (lumped model)">
      <Real unit="rad/s2" start="0.12"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="f_amplitude7" valueReference="49" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the sinusoidal part of the disturbance of mode 7 (lumped model)">
      <Real unit="rad/s2" start="0.28"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="f_amplitude8" valueReference="50" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the sinusoidal part of the disturbance of mode 8 (lumped model)">
      <Real unit="rad/s2" start="0.5"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="g" valueReference="51" causality="parameter" variability="fixed" initial="exact" description="Gravitational acceleration of the physical model (eq. 1)">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="v_s" valueReference="52" causality="parameter" variability="fixed" initial="exact" description="Velocity over which the Coulomb friction F_c tanh(theta'/v_s) changes sign (v_s > 0; physical model)">
      <Real unit="rad/s" start="0.01"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="rtol" valueReference="53" causality="parameter" variability="fixed" initial="exact" description="Relative tolerance of the physical model's integrator (Dormand-Prince 5(4), error-controlled; 2.2e-14 &lt;= rtol &lt; 1)">
      <Real unit="1" start="1e-10"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="atol" valueReference="54" causality="parameter" variability="fixed" initial="exact" description="Absolute tolerance of the physical model's integrator, the same number for theta in rad and theta' in rad/s (0 &lt; atol &lt; 1)">
      <Real unit="rad" start="1e-12"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="I1" valueReference="55" causality="parameter" variability="fixed" initial="exact" description="Nominal moment of inertia I of mode 1 (I > 0; physical model; the controller's a = 1/I)">
      <Real unit="kg.m2" start="0.16666666666666666"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="I2" valueReference="56" causality="parameter" variability="fixed" initial="exact" description="Nominal moment of inertia I of mode 2 (I > 0; physical model; the controller's a = 1/I)">
      <Real unit="kg.m2" start="0.125"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="I3" valueReference="57" causality="parameter" variability="fixed" initial="exact" description="Nominal moment of inertia I of mode 3 (I > 0; physical model; the controller's a = 1/I)">
      <Real unit="kg.m2" start="0.2"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="I4" valueReference="58" causality="parameter" variability="fixed" initial="exact" description="Nominal moment of inertia I of mode 4 (I > 0; physical model; the controller's a = 1/I)">
      <Real unit="kg.m2" start="0.1"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="I5" valueReference="59" causality="parameter" variability="fixed" initial="exact" description="Nominal moment of inertia I of mode 5 (I > 0; physical model; the controller's a = 1/I)">
      <Real unit="kg.m2" start="0.25"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="I6" valueReference="60" causality="parameter" variability="fixed" initial="exact" description="Nominal moment of inertia I of mode 6 (I > 0; physical model; the controller's a = 1/I)">
      <Real unit="kg.m2" start="0.08"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="I7" valueReference="61" causality="parameter" variability="fixed" initial="exact" description="Nominal moment of inertia I of mode 7 (I > 0; physical model; the controller's a = 1/I)">
      <Real unit="kg.m2" start="0.16"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="I8" valueReference="62" causality="parameter" variability="fixed" initial="exact" description="Nominal moment of inertia I of mode 8 (I > 0; physical model; the controller's a = 1/I)">
      <Real unit="kg.m2" start="0.4"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="dI1" valueReference="63" causality="parameter" variability="fixed" initial="exact" description="Inertia error dI of mode 1: the true inertia is I + dI (I + dI > 0; physical model)">
      <Real unit="kg.m2" start="0.016666666666666666"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="dI2" valueReference="64" causality="parameter" variability="fixed" initial="exact" description="Inertia error dI of mode 2: the true inertia is I + dI (I + dI > 0; physical model)">
      <Real unit="kg.m2" start="0.0125"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="dI3" valueReference="65" causality="parameter" variability="fixed" initial="exact" description="Inertia error dI of mode 3: the true inertia is I + dI (I + dI > 0; physical model)">
      <Real unit="kg.m2" start="0.02"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="dI4" valueReference="66" causality="parameter" variability="fixed" initial="exact" description="Inertia error dI of mode 4: the true inertia is I + dI (I + dI > 0; physical model)">
      <Real unit="kg.m2" start="0.01"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="dI5" valueReference="67" causality="parameter" variability="fixed" initial="exact" description="Inertia error dI of mode 5: the true inertia is I + dI (I + dI > 0; physical model)">
      <Real unit="kg.m2" start="0.025"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="dI6" valueReference="68" causality="parameter" variability="fixed" initial="exact" description="Inertia error dI of mode 6: the true inertia is I + dI (I + dI > 0; physical model)">
      <Real unit="kg.m2" start="0.008"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="dI7" valueReference="69" causality="parameter" variability="fixed" initial="exact" description="Inertia error dI of mode 7: the true inertia is I + dI (I + dI > 0; physical model)">
      <Real unit="kg.m2" start="0.016"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="dI8" valueReference="70" causality="parameter" variability="fixed" initial="exact" description="Inertia error dI of mode 8: the true inertia is I + dI (I + dI > 0; physical model)">
      <Real unit="kg.m2" start="0.04"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="d1" valueReference="71" causality="parameter" variability="fixed" initial="exact" description="Nominal viscous friction coefficient d of mode 1 (d >= 0; physical model; the controller's b = d/I)">
      <Real unit="N.m.s/rad" min="0" start="2"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="d2" valueReference="72" causality="parameter" variability="fixed" initial="exact" description="Nominal viscous friction coefficient d of mode 2 (d >= 0; physical model; the controller's b = d/I)">
      <Real unit="N.m.s/rad" min="0" start="1.875"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="d3" valueReference="73" causality="parameter" variability="fixed" initial="exact" description="Nominal viscous friction coefficient d of mode 3 (d >= 0; physical model; the controller's b = d/I)">
      <Real unit="N.m.s/rad" min="0" start="2"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="d4" valueReference="74" causality="parameter" variability="fixed" initial="exact" description="Nominal viscous friction coefficient d of mode 4 (d >= 0; physical model; the controller's b = d/I)">
      <Real unit="N.m.s/rad" min="0" start="1.8"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="d5" valueReference="75" causality="parameter" variability="fixed" initial="exact" description="Nominal viscous friction coefficient d of mode 5 (d >= 0; physical model; the controller's b = d/I)">
      <Real unit="N.m.s/rad" min="0" start="2.25"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="d6" valueReference="76" causality="parameter" variability="fixed" initial="exact" description="Nominal viscous friction coefficient d of mode 6 (d >= 0; physical model; the controller's b = d/I)">
      <Real unit="N.m.s/rad" min="0" start="1.6"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="d7" valueReference="77" causality="parameter" variability="fixed" initial="exact" description="Nominal viscous friction coefficient d of mode 7 (d >= 0; physical model; the controller's b = d/I)">
      <Real unit="N.m.s/rad" min="0" start="2"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="d8" valueReference="78" causality="parameter" variability="fixed" initial="exact" description="Nominal viscous friction coefficient d of mode 8 (d >= 0; physical model; the controller's b = d/I)">
      <Real unit="N.m.s/rad" min="0" start="2.4"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="dd1" valueReference="79" causality="parameter" variability="fixed" initial="exact" description="Error dd of the viscous friction coefficient of mode 1 (physical model)">
      <Real unit="N.m.s/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="dd2" valueReference="80" causality="parameter" variability="fixed" initial="exact" description="Error dd of the viscous friction coefficient of mode 2 (physical model)">
      <Real unit="N.m.s/rad" start="0.1875"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="dd3" valueReference="81" causality="parameter" variability="fixed" initial="exact" description="Error dd of the viscous friction coefficient of mode 3 (physical model)">
      <Real unit="N.m.s/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="dd4" valueReference="82" causality="parameter" variability="fixed" initial="exact" description="Error dd of the viscous friction coefficient of mode 4 (physical model)">
      <Real unit="N.m.s/rad" start="0.18"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="dd5" valueReference="83" causality="parameter" variability="fixed" initial="exact" description="Error dd of the viscous friction coefficient of mode 5 (physical model)">
      <Real unit="N.m.s/rad" start="0.225"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="dd6" valueReference="84" causality="parameter" variability="fixed" initial="exact" description="Error dd of the viscous friction coefficient of mode 6 (physical model)">
      <Real unit="N.m.s/rad" start="0.16"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="dd7" valueReference="85" causality="parameter" variability="fixed" initial="exact" description="Error dd of the viscous friction coefficient of mode 7 (physical model)">
      <Real unit="N.m.s/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="dd8" valueReference="86" causality="parameter" variability="fixed" initial="exact" description="Error dd of the viscous friction coefficient of mode 8 (physical model)">
      <Real unit="N.m.s/rad" start="0.24"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="delta0_1" valueReference="87" causality="parameter" variability="fixed" initial="exact" description="Elastic coefficient delta0 of mode 1 (physical model)">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="delta0_2" valueReference="88" causality="parameter" variability="fixed" initial="exact" description="Elastic coefficient delta0 of mode 2 (physical model)">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="delta0_3" valueReference="89" causality="parameter" variability="fixed" initial="exact" description="Elastic coefficient delta0 of mode 3 (physical model)">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="delta0_4" valueReference="90" causality="parameter" variability="fixed" initial="exact" description="Elastic coefficient delta0 of mode 4 (physical model)">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="delta0_5" valueReference="91" causality="parameter" variability="fixed" initial="exact" description="Elastic coefficient delta0 of mode 5 (physical model)">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="delta0_6" valueReference="92" causality="parameter" variability="fixed" initial="exact" description="Elastic coefficient delta0 of mode 6 (physical model)">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="delta0_7" valueReference="93" causality="parameter" variability="fixed" initial="exact" description="Elastic coefficient delta0 of mode 7 (physical model)">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="delta0_8" valueReference="94" causality="parameter" variability="fixed" initial="exact" description="Elastic coefficient delta0 of mode 8 (physical model)">
      <Real unit="N.m/rad" start="0.2"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="m1" valueReference="95" causality="parameter" variability="fixed" initial="exact" description="Link mass m of mode 1 (m >= 0; physical model; the defaults give I = 4/3 m l^2)">
      <Real unit="kg" min="0" start="0.5"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="m2" valueReference="96" causality="parameter" variability="fixed" initial="exact" description="Link mass m of mode 2 (m >= 0; physical model; the defaults give I = 4/3 m l^2)">
      <Real unit="kg" min="0" start="0.375"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="m3" valueReference="97" causality="parameter" variability="fixed" initial="exact" description="Link mass m of mode 3 (m >= 0; physical model; the defaults give I = 4/3 m l^2)">
      <Real unit="kg" min="0" start="0.6"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="m4" valueReference="98" causality="parameter" variability="fixed" initial="exact" description="Link mass m of mode 4 (m >= 0; physical model; the defaults give I = 4/3 m l^2)">
      <Real unit="kg" min="0" start="0.3"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="m5" valueReference="99" causality="parameter" variability="fixed" initial="exact" description="Link mass m of mode 5 (m >= 0; physical model; the defaults give I = 4/3 m l^2)">
      <Real unit="kg" min="0" start="0.75"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="m6" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="Link mass m of mode 6 (m >= 0; physical model; the defaults give I = 4/3 m l^2)">
      <Real unit="kg" min="0" start="0.24"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="m7" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="Link mass m of mode 7 (m >= 0; physical model; the defaults give I = 4/3 m l^2)">
      <Real unit="kg" min="0" start="0.48"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="m8" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="Link mass m of mode 8 (m >= 0; physical model; the defaults give I = 4/3 m l^2)">
      <Real unit="kg" min="0" start="1.2"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="l1" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="Distance l from the joint to the centre of mass of mode 1 (l > 0; physical model)">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="l2" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="Distance l from the joint to the centre of mass of mode 2 (l > 0; physical model)">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="l3" valueReference="105" causality="parameter" variability="fixed" initial="exact" description="Distance l from the joint to the centre of mass of mode 3 (l > 0; physical model)">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="l4" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="Distance l from the joint to the centre of mass of mode 4 (l > 0; physical model)">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="l5" valueReference="107" causality="parameter" variability="fixed" initial="exact" description="Distance l from the joint to the centre of mass of mode 5 (l > 0; physical model)">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="l6" valueReference="108" causality="parameter" variability="fixed" initial="exact" description="Distance l from the joint to the centre of mass of mode 6 (l > 0; physical model)">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="l7" valueReference="109" causality="parameter" variability="fixed" initial="exact" description="Distance l from the joint to the centre of mass of mode 7 (l > 0; physical model)">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="l8" valueReference="110" causality="parameter" variability="fixed" initial="exact" description="Distance l from the joint to the centre of mass of mode 8 (l > 0; physical model)">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="F_v1" valueReference="111" causality="parameter" variability="fixed" initial="exact" description="Viscous part F_v of the friction f_c of mode 1 (F_v >= 0; physical model)">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="F_v2" valueReference="112" causality="parameter" variability="fixed" initial="exact" description="Viscous part F_v of the friction f_c of mode 2 (F_v >= 0; physical model)">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="F_v3" valueReference="113" causality="parameter" variability="fixed" initial="exact" description="Viscous part F_v of the friction f_c of mode 3 (F_v >= 0; physical model)">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="F_v4" valueReference="114" causality="parameter" variability="fixed" initial="exact" description="Viscous part F_v of the friction f_c of mode 4 (F_v >= 0; physical model)">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="F_v5" valueReference="115" causality="parameter" variability="fixed" initial="exact" description="Viscous part F_v of the friction f_c of mode 5 (F_v >= 0; physical model)">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="F_v6" valueReference="116" causality="parameter" variability="fixed" initial="exact" description="Viscous part F_v of the friction f_c of mode 6 (F_v >= 0; physical model)">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="F_v7" valueReference="117" causality="parameter" variability="fixed" initial="exact" description="Viscous part F_v of the friction f_c of mode 7 (F_v >= 0; physical model)">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="F_v8" valueReference="118" causality="parameter" variability="fixed" initial="exact" description="Viscous part F_v of the friction f_c of mode 8 (F_v >= 0; physical model)">
      <Real unit="N.m.s/rad" min="0" start="0.05"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="F_c1" valueReference="119" causality="parameter" variability="fixed" initial="exact" description="Coulomb part F_c of the friction f_c of mode 1 (F_c >= 0; physical model)">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="F_c2" valueReference="120" causality="parameter" variability="fixed" initial="exact" description="Coulomb part F_c of the friction f_c of mode 2 (F_c >= 0; physical model)">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="F_c3" valueReference="121" causality="parameter" variability="fixed" initial="exact" description="Coulomb part F_c of the friction f_c of mode 3 (F_c >= 0; physical model)">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="F_c4" valueReference="122" causality="parameter" variability="fixed" initial="exact" description="Coulomb part F_c of the friction f_c of mode 4 (F_c >= 0; physical model)">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="F_c5" valueReference="123" causality="parameter" variability="fixed" initial="exact" description="Coulomb part F_c of the friction f_c of mode 5 (F_c >= 0; physical model)">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="F_c6" valueReference="124" causality="parameter" variability="fixed" initial="exact" description="Coulomb part F_c of the friction f_c of mode 6 (F_c >= 0; physical model)">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="F_c7" valueReference="125" causality="parameter" variability="fixed" initial="exact" description="Coulomb part F_c of the friction f_c of mode 7 (F_c >= 0; physical model)">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="F_c8" valueReference="126" causality="parameter" variability="fixed" initial="exact" description="Coulomb part F_c of the friction f_c of mode 8 (F_c >= 0; physical model)">
      <Real unit="N.m" min="0" start="0.1"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="plant_model_code" valueReference="127" causality="parameter" variability="fixed" initial="exact" description="plant_model as a plain Integer, for tools that do not read Enumerations: 0 = as plant_model says (default), 1 = lumped, 2 = physical; any other value overrides plant_model">
      <Integer start="0" min="0" max="2"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="der(theta)" valueReference="128" causality="local" variability="continuous" initial="calculated" description="theta' = omega (Model Exchange's derivative of the state theta)">
      <Real unit="rad/s" derivative="4"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="der(omega)" valueReference="129" causality="local" variability="continuous" initial="calculated" description="theta'' of the active mode under the torque u (Model Exchange's derivative of the state omega)">
      <Real unit="rad/s2" derivative="5"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="friction_model" valueReference="130" causality="parameter" variability="fixed" initial="exact" description="The physical model's friction: smooth (F_c tanh(theta'/v_s), the default) or stick_slip (static friction F_s_i at rest); the lumped model has none">
      <Enumeration declaredType="FrictionModel" start="1"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="F_s1" valueReference="131" causality="parameter" variability="fixed" initial="exact" description="Static friction F_s of mode 1: the largest torque friction holds at rest (F_s >= F_c; stick_slip only)">
      <Real unit="N.m" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="F_s2" valueReference="132" causality="parameter" variability="fixed" initial="exact" description="Static friction F_s of mode 2: the largest torque friction holds at rest (F_s >= F_c; stick_slip only)">
      <Real unit="N.m" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="F_s3" valueReference="133" causality="parameter" variability="fixed" initial="exact" description="Static friction F_s of mode 3: the largest torque friction holds at rest (F_s >= F_c; stick_slip only)">
      <Real unit="N.m" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="F_s4" valueReference="134" causality="parameter" variability="fixed" initial="exact" description="Static friction F_s of mode 4: the largest torque friction holds at rest (F_s >= F_c; stick_slip only)">
      <Real unit="N.m" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="F_s5" valueReference="135" causality="parameter" variability="fixed" initial="exact" description="Static friction F_s of mode 5: the largest torque friction holds at rest (F_s >= F_c; stick_slip only)">
      <Real unit="N.m" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="F_s6" valueReference="136" causality="parameter" variability="fixed" initial="exact" description="Static friction F_s of mode 6: the largest torque friction holds at rest (F_s >= F_c; stick_slip only)">
      <Real unit="N.m" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="F_s7" valueReference="137" causality="parameter" variability="fixed" initial="exact" description="Static friction F_s of mode 7: the largest torque friction holds at rest (F_s >= F_c; stick_slip only)">
      <Real unit="N.m" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="F_s8" valueReference="138" causality="parameter" variability="fixed" initial="exact" description="Static friction F_s of mode 8: the largest torque friction holds at rest (F_s >= F_c; stick_slip only)">
      <Real unit="N.m" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="event_indicator_friction" valueReference="139" causality="local" variability="continuous" initial="calculated" description="Model Exchange's event indicator: theta' s while sliding in direction s (0 at a stop), F_s_i - |tau| while stuck (0 at breakaway), 1 when there is no stick-slip friction">
      <Real unit="1"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies="3"/>
      <Unknown index="7" dependencies="2 3"/>
    </Outputs>
    <Derivatives>
      <Unknown index="129" dependencies="5"/>
      <Unknown index="130" dependencies="2 3 4 5"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="4" dependencies="17"/>
      <Unknown index="5" dependencies="18"/>
      <Unknown index="6" dependencies="3 19 20 25"/>
      <Unknown index="7" dependencies="2 3 12 13 14 15 16 17 18 19 20 25 27 40 41 42 43 44 45 46 47 48 49 50 51 52 53 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 131 132 133 134 135 136 137 138 139"/>
      <Unknown index="129" dependencies="18"/>
      <Unknown index="130" dependencies="2 3 8 9 10 11 12 13 14 15 16 17 18 19 20 25 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 131 132 133 134 135 136 137 138 139"/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
