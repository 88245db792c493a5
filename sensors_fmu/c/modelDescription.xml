<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="NavigationSensorsC" guid="{a0eadaae-96ea-5376-bdeb-d3dc9516e9cc}" generationTool="C against the FMI 2.0 headers (interface: auv_fmi.packaging.c_model)" variableNamingConvention="structured" description="Navigation sensors of an AUV: noise, bias, sample and hold, latency, position-fix dropouts, in C (same as NavigationSensors, the same random numbers)" author="auv-fmi">
  <CoSimulation canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="NavigationSensorsC" canNotUseMemoryManagementFunctions="true">
    <SourceFiles>
      <File name="navigationsensors.c"/>
    </SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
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
    <ScalarVariable name="position_noise" valueReference="0" description="position fix (x, y): white noise, 1 sigma per sample [m]" causality="parameter" variability="fixed">
      <Real start="0.05" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position_bias" valueReference="1" description="position fix (x, y): turn-on bias, 1 sigma, drawn once per run [m]" causality="parameter" variability="fixed">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="position_bias_walk" valueReference="2" description="position fix (x, y): random walk of the bias, m per square root of a second" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="position_rate" valueReference="3" description="position fix (x, y): sample rate [Hz]; 0: every communication step" causality="parameter" variability="fixed">
      <Real start="5" unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="position_latency" valueReference="4" description="position fix (x, y): delay from the time of validity to the report [s]" causality="parameter" variability="fixed">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="depth_noise" valueReference="5" description="depth sensor (z): white noise, 1 sigma per sample [m]" causality="parameter" variability="fixed">
      <Real start="0.02" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="depth_bias" valueReference="6" description="depth sensor (z): turn-on bias, 1 sigma, drawn once per run [m]" causality="parameter" variability="fixed">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="depth_bias_walk" valueReference="7" description="depth sensor (z): random walk of the bias, m per square root of a second" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="depth_rate" valueReference="8" description="depth sensor (z): sample rate [Hz]; 0: every communication step" causality="parameter" variability="fixed">
      <Real start="10" unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="depth_latency" valueReference="9" description="depth sensor (z): delay from the time of validity to the report [s]" causality="parameter" variability="fixed">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="heading_noise" valueReference="10" description="heading (psi): white noise, 1 sigma per sample [rad]" causality="parameter" variability="fixed">
      <Real start="0.0174532925199433" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="heading_bias" valueReference="11" description="heading (psi): turn-on bias, 1 sigma, drawn once per run [rad]" causality="parameter" variability="fixed">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="heading_bias_walk" valueReference="12" description="heading (psi): random walk of the bias, rad per square root of a second" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="heading_rate" valueReference="13" description="heading (psi): sample rate [Hz]; 0: every communication step" causality="parameter" variability="fixed">
      <Real start="50" unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="heading_latency" valueReference="14" description="heading (psi): delay from the time of validity to the report [s]" causality="parameter" variability="fixed">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate_noise" valueReference="15" description="yaw-rate gyro (r): white noise, 1 sigma per sample [rad/s]" causality="parameter" variability="fixed">
      <Real start="0.001221730476396031" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate_bias" valueReference="16" description="yaw-rate gyro (r): turn-on bias, 1 sigma, drawn once per run [rad/s]" causality="parameter" variability="fixed">
      <Real start="0.008726646259971648" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate_bias_walk" valueReference="17" description="yaw-rate gyro (r): random walk of the bias, rad/s per square root of a second" causality="parameter" variability="fixed">
      <Real start="4.848136811095361e-06"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate_rate" valueReference="18" description="yaw-rate gyro (r): sample rate [Hz]; 0: every communication step" causality="parameter" variability="fixed">
      <Real start="100" unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate_latency" valueReference="19" description="yaw-rate gyro (r): delay from the time of validity to the report [s]" causality="parameter" variability="fixed">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_noise" valueReference="20" description="DVL (u, v, w): white noise, 1 sigma per sample [m/s]" causality="parameter" variability="fixed">
      <Real start="0.01" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_bias" valueReference="21" description="DVL (u, v, w): turn-on bias, 1 sigma, drawn once per run [m/s]" causality="parameter" variability="fixed">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_bias_walk" valueReference="22" description="DVL (u, v, w): random walk of the bias, m/s per square root of a second" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_rate" valueReference="23" description="DVL (u, v, w): sample rate [Hz]; 0: every communication step" causality="parameter" variability="fixed">
      <Real start="5" unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_latency" valueReference="24" description="DVL (u, v, w): delay from the time of validity to the report [s]" causality="parameter" variability="fixed">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_noise" valueReference="25" description="accelerometers (a_x, a_y, a_z): white noise, 1 sigma per sample [m/s2]" causality="parameter" variability="fixed">
      <Real start="0.01176798" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_bias" valueReference="26" description="accelerometers (a_x, a_y, a_z): turn-on bias, 1 sigma, drawn once per run [m/s2]" causality="parameter" variability="fixed">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_bias_walk" valueReference="27" description="accelerometers (a_x, a_y, a_z): random walk of the bias, m/s2 per square root of a second" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_rate" valueReference="28" description="accelerometers (a_x, a_y, a_z): sample rate [Hz]; 0: every communication step" causality="parameter" variability="fixed">
      <Real start="100" unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_latency" valueReference="29" description="accelerometers (a_x, a_y, a_z): delay from the time of validity to the report [s]" causality="parameter" variability="fixed">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="fix_dropout_start" valueReference="30" description="start of the first position-fix dropout [s]" causality="parameter" variability="fixed">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="fix_dropout_duration" valueReference="31" description="length of a position-fix dropout; 0: none [s]" causality="parameter" variability="fixed">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="fix_dropout_period" valueReference="32" description="time between dropout starts; 0: a single dropout [s]" causality="parameter" variability="fixed">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="33" description="seed of the noise and bias streams" causality="parameter" variability="fixed">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="x_true" valueReference="34" description="true world x position [m]" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_true" valueReference="35" description="true world y position [m]" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z_true" valueReference="36" description="true depth, down [m]" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="psi_true" valueReference="37" description="true heading, not wrapped [rad]" causality="input" variability="continuous">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u_true" valueReference="38" description="true surge velocity over ground [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_true" valueReference="39" description="true sway velocity over ground [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="r_true" valueReference="40" description="true yaw rate [rad/s]" causality="input" variability="continuous">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_true" valueReference="41" description="true heave velocity [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="udot_true" valueReference="42" description="true surge acceleration [m/s2]" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="vdot_true" valueReference="43" description="true sway acceleration [m/s2]" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wdot_true" valueReference="44" description="true heave acceleration [m/s2]" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="45" description="measured world x position [m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="46" description="measured world y position [m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="47" description="measured depth, down [m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="48" description="measured heading, not wrapped [rad]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="49" description="measured surge velocity over ground [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="50" description="measured sway velocity over ground [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="51" description="measured yaw rate [rad/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="52" description="measured heave velocity [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a_x" valueReference="53" description="measured specific force, body x (udot - v r) [m/s2]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_y" valueReference="54" description="measured specific force, body y (vdot + u r) [m/s2]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_z" valueReference="55" description="measured specific force, z (wdot) [m/s2]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="position_time" valueReference="56" description="time of validity of the position fix (x, y) report [s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="depth_time" valueReference="57" description="time of validity of the depth sensor (z) report [s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="heading_time" valueReference="58" description="time of validity of the heading (psi) report [s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate_time" valueReference="59" description="time of validity of the yaw-rate gyro (r) report [s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_time" valueReference="60" description="time of validity of the DVL (u, v, w) report [s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_time" valueReference="61" description="time of validity of the accelerometers (a_x, a_y, a_z) report [s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
