<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="SwitchedManipulator"
  guid="{4b0e50b2-6de2-516c-f1ec-714a8313112e}"
  description="Single-link robot joint as a switched linear plant: theta'' = -b_i theta' + a_i u - f_i(t), mode i chosen by a switching signal sigma(t)"
  author="smc-fmu contributors"
  version="0.1.0"
  generationTool="smc-fmu fmu-package"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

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
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="SwitchingLaw" description="How the active mode sigma(t) is chosen">
      <Enumeration>
        <Item name="periodic" value="1" description="Alternate between mode 1 and 2 every tau_D seconds"/>
        <Item name="random" value="2" description="Random switching with average dwell time tau_a and chatter bound N0, reproducible from seed"/>
        <Item name="external" value="3" description="The mode is the input mode_in, held over each communication step"/>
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
    <ScalarVariable name="mode_in" valueReference="2" causality="input" variability="discrete" description="Commanded mode (1 or 2), used only when switching_law = external">
      <Integer start="1" min="1" max="2"/>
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
    <ScalarVariable name="sigma" valueReference="5" causality="output" variability="discrete" initial="calculated" description="Active mode (1 or 2)">
      <Integer min="1" max="2"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="f" valueReference="6" causality="output" variability="continuous" initial="calculated" description="Lumped disturbance of the active mode, f_i(t) = f_offset_i + f_amplitude_i sin(f_frequency t)">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="a1" valueReference="7" causality="parameter" variability="fixed" initial="exact" description="Input gain a = 1/I of mode 1 (a > 0)">
      <Real unit="rad/(N.m.s2)" start="6"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="a2" valueReference="8" causality="parameter" variability="fixed" initial="exact" description="Input gain a = 1/I of mode 2 (a > 0)">
      <Real unit="rad/(N.m.s2)" start="8"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="b1" valueReference="9" causality="parameter" variability="fixed" initial="exact" description="Viscous damping b = d/I of mode 1 (b >= 0)">
      <Real unit="1/s" start="12" min="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="b2" valueReference="10" causality="parameter" variability="fixed" initial="exact" description="Viscous damping b = d/I of mode 2 (b >= 0)">
      <Real unit="1/s" start="15" min="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="f_offset1" valueReference="11" causality="parameter" variability="fixed" initial="exact" description="Constant part of the disturbance of mode 1">
      <Real unit="rad/s2" start="3"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="f_offset2" valueReference="12" causality="parameter" variability="fixed" initial="exact" description="Constant part of the disturbance of mode 2">
      <Real unit="rad/s2" start="2"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="f_amplitude1" valueReference="13" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the sinusoidal part of the disturbance of mode 1">
      <Real unit="rad/s2" start="0.3"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="f_amplitude2" valueReference="14" causality="parameter" variability="fixed" initial="exact" description="Amplitude of the sinusoidal part of the disturbance of mode 2">
      <Real unit="rad/s2" start="0.2"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="f_frequency" valueReference="15" causality="parameter" variability="fixed" initial="exact" description="Angular frequency of the sinusoidal part of the disturbance (both modes)">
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
    <ScalarVariable name="mode_start" valueReference="18" causality="parameter" variability="fixed" initial="exact" description="Mode active at the start time (periodic and random laws)">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="switching_law" valueReference="19" causality="parameter" variability="fixed" initial="exact" description="How sigma(t) is chosen: periodic, random or external">
      <Enumeration declaredType="SwitchingLaw" start="1"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="tau_D" valueReference="20" causality="parameter" variability="fixed" initial="exact" description="Dwell time of the periodic law (tau_D > 0)">
      <Real unit="s" start="2"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="tau_a" valueReference="21" causality="parameter" variability="fixed" initial="exact" description="Average dwell time of the random law (tau_a > 0)">
      <Real unit="s" start="0.5"/>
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
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies="3"/>
      <Unknown index="7" dependencies="3"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4" dependencies="17"/>
      <Unknown index="5" dependencies="18"/>
      <Unknown index="6" dependencies="3 19 20 25"/>
      <Unknown index="7" dependencies="3 12 13 14 15 16 19 20 25"/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
