<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="ThrustAllocationC" guid="{5dcf77f2-739b-59b7-9b63-1c5c00c2b970}" generationTool="C against the FMI 2.0 headers (interface: auv_fmi.packaging.c_model)" variableNamingConvention="structured" description="Thrust allocation with roll and pitch hold for the BlueROV2 Heavy's eight T200 thrusters, in C (same as ThrustAllocation)" author="auv-fmi">
  <CoSimulation canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="ThrustAllocationC" canNotUseMemoryManagementFunctions="true">
    <SourceFiles>
      <File name="thrustallocation.c"/>
    </SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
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
    <ScalarVariable name="omega" valueReference="0" description="natural frequency of the roll and pitch hold [rad/s]" causality="parameter" variability="fixed">
      <Real start="8" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="zeta" valueReference="1" description="damping ratio of the roll and pitch hold [1]" causality="parameter" variability="fixed">
      <Real start="1" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="I_x" valueReference="2" description="roll inertia [kg m2]" causality="parameter" variability="fixed">
      <Real start="0.26" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="I_y" valueReference="3" description="pitch inertia [kg m2]" causality="parameter" variability="fixed">
      <Real start="0.23" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="K_pdot" valueReference="4" description="roll added inertia (Fossen's sign, &lt;= 0) [kg m2]" causality="parameter" variability="fixed">
      <Real start="-0.189" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M_qdot" valueReference="5" description="pitch added inertia (Fossen's sign, &lt;= 0) [kg m2]" causality="parameter" variability="fixed">
      <Real start="-0.135" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="weight_1" valueReference="6" description="allocation weight of T1: larger, less used [1]" causality="parameter" variability="fixed">
      <Real start="1" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="weight_2" valueReference="7" description="allocation weight of T2: larger, less used [1]" causality="parameter" variability="fixed">
      <Real start="1" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="weight_3" valueReference="8" description="allocation weight of T3: larger, less used [1]" causality="parameter" variability="fixed">
      <Real start="1" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="weight_4" valueReference="9" description="allocation weight of T4: larger, less used [1]" causality="parameter" variability="fixed">
      <Real start="1" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="weight_5" valueReference="10" description="allocation weight of T5: larger, less used [1]" causality="parameter" variability="fixed">
      <Real start="1" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="weight_6" valueReference="11" description="allocation weight of T6: larger, less used [1]" causality="parameter" variability="fixed">
      <Real start="1" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="weight_7" valueReference="12" description="allocation weight of T7: larger, less used [1]" causality="parameter" variability="fixed">
      <Real start="1" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="weight_8" valueReference="13" description="allocation weight of T8: larger, less used [1]" causality="parameter" variability="fixed">
      <Real start="1" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="tau_u" valueReference="14" description="surge force demanded by the controller [N]" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_r" valueReference="15" description="yaw moment demanded by the controller [N m]" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_w" valueReference="16" description="heave force demanded by the controller, down [N]" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="17" description="roll [rad]" causality="input" variability="continuous">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="18" description="pitch [rad]" causality="input" variability="continuous">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="p" valueReference="19" description="roll rate [rad/s]" causality="input" variability="continuous">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="q" valueReference="20" description="pitch rate [rad/s]" causality="input" variability="continuous">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="V_1" valueReference="21" description="normalised command of T1 [1]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="V_2" valueReference="22" description="normalised command of T2 [1]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="V_3" valueReference="23" description="normalised command of T3 [1]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="V_4" valueReference="24" description="normalised command of T4 [1]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="V_5" valueReference="25" description="normalised command of T5 [1]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="V_6" valueReference="26" description="normalised command of T6 [1]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="V_7" valueReference="27" description="normalised command of T7 [1]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="V_8" valueReference="28" description="normalised command of T8 [1]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="tau_p" valueReference="29" description="roll moment demanded by the attitude hold [N m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q" valueReference="30" description="pitch moment demanded by the attitude hold [N m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="share" valueReference="31" description="share of the demanded wrench delivered, 1 unless a thrust saturates [1]" causality="output" variability="continuous" initial="exact">
      <Real start="1" unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
