<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="OceanCurrentC" guid="{abed7d1f-f2bc-5eb0-85a6-cb407409dc01}" generationTool="C against the FMI 2.0 headers (interface: auv_fmi.packaging.c_model)" variableNamingConvention="structured" description="Ocean current as bounded first-order Gauss-Markov processes (Fossen), in C (same as OceanCurrent, the same random numbers)" author="auv-fmi">
  <CoSimulation canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="OceanCurrentC" canNotUseMemoryManagementFunctions="true">
    <SourceFiles>
      <File name="oceancurrent.c"/>
    </SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Log messages with fmi2Warning status."/>
    <Category name="logStatusDiscard" description="Log messages with fmi2Discard status."/>
    <Category name="logStatusError" description="Log messages with fmi2Error status."/>
    <Category name="logStatusFatal" description="Log messages with fmi2Fatal status."/>
    <Category name="logAll" description="Log all messages."/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="300.0" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="speed_mean" valueReference="0" description="mean current speed [m/s]" causality="parameter" variability="fixed">
      <Real start="0.1" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="speed_sigma" valueReference="1" description="stationary standard deviation of the speed [m/s]" causality="parameter" variability="fixed">
      <Real start="0.02" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="speed_mu" valueReference="2" description="Gauss-Markov constant mu of the speed, 1/correlation time [1/s]" causality="parameter" variability="fixed">
      <Real start="0.01" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="speed_min" valueReference="3" description="lower bound of the speed [m/s]" causality="parameter" variability="fixed">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="speed_max" valueReference="4" description="upper bound of the speed [m/s]" causality="parameter" variability="fixed">
      <Real start="0.2" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="direction_mean" valueReference="5" description="mean direction of the flow, from world x toward y [rad]" causality="parameter" variability="fixed">
      <Real start="0.5235987755982988" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="direction_sigma" valueReference="6" description="stationary standard deviation of the direction [rad]" causality="parameter" variability="fixed">
      <Real start="0.1745" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="direction_mu" valueReference="7" description="Gauss-Markov constant mu of the direction [1/s]" causality="parameter" variability="fixed">
      <Real start="0.01" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="vertical" valueReference="8" description="vertical current velocity, z down [m/s]" causality="parameter" variability="fixed">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="9" description="seed of the noise streams" causality="parameter" variability="fixed">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="current_x" valueReference="10" description="current velocity, world x [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0.08660254037844388" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="current_y" valueReference="11" description="current velocity, world y [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0.05" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="current_z" valueReference="12" description="current velocity, world z, down [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="13" description="current speed [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0.1" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="direction" valueReference="14" description="current direction, from world x toward y [rad]" causality="output" variability="continuous" initial="exact">
      <Real start="0.5235987755982988" unit="rad"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
