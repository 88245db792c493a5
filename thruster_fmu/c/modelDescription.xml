<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="ThrustersC" guid="{46631ade-4da6-56a8-92e1-c79593655459}" generationTool="C against the FMI 2.0 headers (interface: auv_fmi.packaging.c_model)" variableNamingConvention="structured" description="Thruster dynamics: first-order lag, amplitude and rate limits, dead zone, in C (same as Thrusters)" author="auv-fmi">
  <CoSimulation canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="ThrustersC" canNotUseMemoryManagementFunctions="true">
    <SourceFiles>
      <File name="thrusters.c"/>
    </SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/s">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="N/s">
      <BaseUnit kg="1" m="1" s="-3"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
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
    <ScalarVariable name="lag_u" valueReference="0" description="surge thrust: time constant of the first-order lag; 0: none [s]" causality="parameter" variability="fixed">
      <Real start="0.2" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="lag_r" valueReference="1" description="yaw moment: time constant of the first-order lag; 0: none [s]" causality="parameter" variability="fixed">
      <Real start="0.2" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="lag_w" valueReference="2" description="heave thrust: time constant of the first-order lag; 0: none [s]" causality="parameter" variability="fixed">
      <Real start="0.2" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="tau_u_max" valueReference="3" description="surge thrust: amplitude limit; 0: none [N]" causality="parameter" variability="fixed">
      <Real start="500" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_r_max" valueReference="4" description="yaw moment: amplitude limit; 0: none [N m]" causality="parameter" variability="fixed">
      <Real start="200" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_w_max" valueReference="5" description="heave thrust: amplitude limit; 0: none [N]" causality="parameter" variability="fixed">
      <Real start="500" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rate_u_max" valueReference="6" description="surge thrust: rate limit; 0: none [N/s]" causality="parameter" variability="fixed">
      <Real start="2000" unit="N/s"/>
    </ScalarVariable>
    <ScalarVariable name="rate_r_max" valueReference="7" description="yaw moment: rate limit; 0: none [N m/s]" causality="parameter" variability="fixed">
      <Real start="800" unit="N.m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rate_w_max" valueReference="8" description="heave thrust: rate limit; 0: none [N/s]" causality="parameter" variability="fixed">
      <Real start="2000" unit="N/s"/>
    </ScalarVariable>
    <ScalarVariable name="dead_zone_u" valueReference="9" description="surge thrust: dead zone: smaller commands give no thrust [N]" causality="parameter" variability="fixed">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="dead_zone_r" valueReference="10" description="yaw moment: dead zone: smaller commands give no thrust [N m]" causality="parameter" variability="fixed">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="dead_zone_w" valueReference="11" description="heave thrust: dead zone: smaller commands give no thrust [N]" causality="parameter" variability="fixed">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="h_max" valueReference="12" description="largest sub-step where the rate limit binds [s]" causality="parameter" variability="fixed">
      <Real start="0.001" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="tau_u_cmd" valueReference="13" description="commanded surge thrust [N]" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_r_cmd" valueReference="14" description="commanded yaw moment [N m]" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_w_cmd" valueReference="15" description="commanded heave thrust [N]" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_u" valueReference="16" description="delivered surge thrust, mean over the step [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_r" valueReference="17" description="delivered yaw moment, mean over the step [N m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_w" valueReference="18" description="delivered heave thrust, mean over the step [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
