<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="FirstOrderLag"
  guid="{2723ec93-cab8-6b24-b0f2-e9dcc924c6da}"
  description="First-order lag T y' = K u - y: the test model of the fmi-cosim layer"
  author="smc-fmu contributors"
  version="0.1.0"
  generationTool="fmi-cosim"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="FirstOrderLag"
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
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="Method" description="How a step advances y">
      <Enumeration>
        <Item name="exact" value="1" description="The exact solution with u held over the step"/>
        <Item name="euler" value="2" description="One explicit Euler step"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Lifecycle events"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.01"/>

  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="u" valueReference="1" causality="input" variability="continuous" description="Input, held over each step">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="y" valueReference="2" causality="output" variability="continuous" initial="calculated" description="Output, the lag's state">
      <Real/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="K" valueReference="3" causality="parameter" variability="tunable" description="Gain">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="T" valueReference="4" causality="parameter" variability="fixed" description="Time constant (T &gt; 0: its minimum is Modelica's Constants.small)">
      <Real unit="s" min="1e-60" start="1"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="y_start" valueReference="5" causality="parameter" variability="fixed" description="y at the start time">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="method" valueReference="6" causality="parameter" variability="fixed" description="How a step advances y">
      <Enumeration declaredType="Method" start="1"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="frozen" valueReference="7" causality="input" variability="discrete" description="While true, y holds">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3" dependencies="6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
