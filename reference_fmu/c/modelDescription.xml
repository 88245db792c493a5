<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="HelixReferenceC" guid="{2a98e63d-fb5d-5f24-b58c-5e306ac31268}" generationTool="C against the FMI 2.0 headers (interface: auv_fmi.packaging.c_model)" variableNamingConvention="structured" description="Helical reference trajectory and its first three derivatives, in C (same as HelixReference)" author="auv-fmi">
  <CoSimulation canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="HelixReferenceC" canNotUseMemoryManagementFunctions="true">
    <SourceFiles>
      <File name="helixreference.c"/>
    </SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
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
    <ScalarVariable name="radius" valueReference="0" description="helix radius R [m]" causality="parameter" variability="fixed">
      <Real start="10" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="1" description="angular rate of the reference around the helix axis [rad/s]" causality="parameter" variability="fixed">
      <Real start="0.05" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_center" valueReference="2" description="x of the helix axis [m]" causality="parameter" variability="fixed">
      <Real start="5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_center" valueReference="3" description="y of the helix axis [m]" causality="parameter" variability="fixed">
      <Real start="5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z_start" valueReference="4" description="z_d at t = 0 [m]" causality="parameter" variability="fixed">
      <Real start="2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z_rate" valueReference="5" description="climb rate dz_d/dt [m/s]" causality="parameter" variability="fixed">
      <Real start="0.1" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_d" valueReference="6" description="reference x [m]" causality="output" variability="continuous" initial="exact">
      <Real start="5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_d" valueReference="7" description="reference y [m]" causality="output" variability="continuous" initial="exact">
      <Real start="15" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z_d" valueReference="8" description="reference z [m]" causality="output" variability="continuous" initial="exact">
      <Real start="2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dx_d" valueReference="9" description="first derivative of reference x [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0.5" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dy_d" valueReference="10" description="first derivative of reference y [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="-0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dz_d" valueReference="11" description="first derivative of reference z [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0.1" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ddx_d" valueReference="12" description="second derivative of reference x [m/s2]" causality="output" variability="continuous" initial="exact">
      <Real start="-0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ddy_d" valueReference="13" description="second derivative of reference y [m/s2]" causality="output" variability="continuous" initial="exact">
      <Real start="-0.025" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ddz_d" valueReference="14" description="second derivative of reference z [m/s2]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="dddx_d" valueReference="15" description="third derivative of reference x [m/s3]" causality="output" variability="continuous" initial="exact">
      <Real start="-0.00125" unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="dddy_d" valueReference="16" description="third derivative of reference y [m/s3]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="dddz_d" valueReference="17" description="third derivative of reference z [m/s3]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s3"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
