<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="T200ThrustersC" guid="{9ac2a585-f7aa-5dc2-944a-8ee56b525f4b}" generationTool="C against the FMI 2.0 headers (interface: auv_fmi.packaging.c_model)" variableNamingConvention="structured" description="Eight Blue Robotics T200 thrusters of the BlueROV2 Heavy: thrust curve, motor dynamics, body wrench, in C (same as T200Thrusters)" author="auv-fmi">
  <CoSimulation canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="T200ThrustersC" canNotUseMemoryManagementFunctions="true">
    <SourceFiles>
      <File name="t200thrusters.c"/>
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
    <ScalarVariable name="h_max" valueReference="0" description="largest internal RK4 step of the motor dynamics [s]" causality="parameter" variability="fixed">
      <Real start="0.001" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="V_1" valueReference="1" description="normalised command of thruster T1, from -1 to 1 (beyond: clipped) [1]" causality="input" variability="continuous">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="V_2" valueReference="2" description="normalised command of thruster T2, from -1 to 1 (beyond: clipped) [1]" causality="input" variability="continuous">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="V_3" valueReference="3" description="normalised command of thruster T3, from -1 to 1 (beyond: clipped) [1]" causality="input" variability="continuous">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="V_4" valueReference="4" description="normalised command of thruster T4, from -1 to 1 (beyond: clipped) [1]" causality="input" variability="continuous">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="V_5" valueReference="5" description="normalised command of thruster T5, from -1 to 1 (beyond: clipped) [1]" causality="input" variability="continuous">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="V_6" valueReference="6" description="normalised command of thruster T6, from -1 to 1 (beyond: clipped) [1]" causality="input" variability="continuous">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="V_7" valueReference="7" description="normalised command of thruster T7, from -1 to 1 (beyond: clipped) [1]" causality="input" variability="continuous">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="V_8" valueReference="8" description="normalised command of thruster T8, from -1 to 1 (beyond: clipped) [1]" causality="input" variability="continuous">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_1" valueReference="9" description="thrust of T1 along its axis, mean over the step [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_2" valueReference="10" description="thrust of T2 along its axis, mean over the step [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_3" valueReference="11" description="thrust of T3 along its axis, mean over the step [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_4" valueReference="12" description="thrust of T4 along its axis, mean over the step [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_5" valueReference="13" description="thrust of T5 along its axis, mean over the step [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_6" valueReference="14" description="thrust of T6 along its axis, mean over the step [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_7" valueReference="15" description="thrust of T7 along its axis, mean over the step [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_8" valueReference="16" description="thrust of T8 along its axis, mean over the step [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_u" valueReference="17" description="body force X, surge [N] of the eight thrusts, mean over the step" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_v" valueReference="18" description="body force Y, sway [N] of the eight thrusts, mean over the step" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_w" valueReference="19" description="body force Z, heave, down [N] of the eight thrusts, mean over the step" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_p" valueReference="20" description="body moment K, roll [N m] of the eight thrusts, mean over the step" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q" valueReference="21" description="body moment M, pitch [N m] of the eight thrusts, mean over the step" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_r" valueReference="22" description="body moment N, yaw [N m] of the eight thrusts, mean over the step" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
