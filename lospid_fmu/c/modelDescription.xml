<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="LOSPIDControllerC" guid="{6c769625-16ba-5df8-900d-4e4acc875fe8}" generationTool="C against the FMI 2.0 headers (interface: auv_fmi.packaging.c_model)" variableNamingConvention="structured" description="Line-of-sight guidance with PID autopilots, in C (same as LOSPIDController): the baseline for ARCController" author="auv-fmi">
  <CoSimulation canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="LOSPIDControllerC" canNotUseMemoryManagementFunctions="true">
    <SourceFiles>
      <File name="lospidcontroller.c"/>
    </SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" rad="-1" s="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" rad="-1" s="-2"/>
    </Unit>
    <Unit name="N.m/rad.s">
      <BaseUnit kg="1" m="2" rad="-1" s="-3"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N/m.s">
      <BaseUnit kg="1" s="-3"/>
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
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit rad="1" s="-2"/>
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
    <ScalarVariable name="switch_distance" valueReference="0" description="switch_distance [m]" causality="parameter" variability="fixed">
      <Real start="2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="lookahead" valueReference="1" description="lookahead [m]" causality="parameter" variability="fixed">
      <Real start="1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="k_at" valueReference="2" description="k_at [1/s]" causality="parameter" variability="fixed">
      <Real start="1" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="u_max" valueReference="3" description="u_max [m/s]" causality="parameter" variability="fixed">
      <Real start="1.5" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="kp_u" valueReference="4" description="kp_u [N s/m]" causality="parameter" variability="fixed">
      <Real start="1500" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="ki_u" valueReference="5" description="ki_u [N/m]" causality="parameter" variability="fixed">
      <Real start="200" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="kp_psi" valueReference="6" description="kp_psi [N m/rad]" causality="parameter" variability="fixed">
      <Real start="1600" unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="ki_psi" valueReference="7" description="ki_psi [N m/rad s]" causality="parameter" variability="fixed">
      <Real start="20" unit="N.m/rad.s"/>
    </ScalarVariable>
    <ScalarVariable name="kd_psi" valueReference="8" description="kd_psi [N m s/rad]" causality="parameter" variability="fixed">
      <Real start="600" unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="kp_z" valueReference="9" description="kp_z [N/m]" causality="parameter" variability="fixed">
      <Real start="1500" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="ki_z" valueReference="10" description="ki_z [N/m s]" causality="parameter" variability="fixed">
      <Real start="100" unit="N/m.s"/>
    </ScalarVariable>
    <ScalarVariable name="kd_z" valueReference="11" description="kd_z [N s/m]" causality="parameter" variability="fixed">
      <Real start="1500" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="integral_limit_u" valueReference="12" description="integral_limit_u [N]" causality="parameter" variability="fixed">
      <Real start="300" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="integral_limit_psi" valueReference="13" description="integral_limit_psi [N m]" causality="parameter" variability="fixed">
      <Real start="50" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="integral_limit_z" valueReference="14" description="integral_limit_z [N]" causality="parameter" variability="fixed">
      <Real start="100" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_u_max" valueReference="15" description="tau_u_max [N]" causality="parameter" variability="fixed">
      <Real start="500" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_r_max" valueReference="16" description="tau_r_max [N m]" causality="parameter" variability="fixed">
      <Real start="200" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_w_max" valueReference="17" description="tau_w_max [N]" causality="parameter" variability="fixed">
      <Real start="500" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="18" description="plant x [m]" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="19" description="plant y [m]" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="20" description="plant z [m]" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="21" description="plant psi [rad]" causality="input" variability="continuous">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="22" description="plant u [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="23" description="plant v [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="24" description="plant r [rad/s]" causality="input" variability="continuous">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="25" description="plant w [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_d" valueReference="26" description="reference x_d [m]" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_d" valueReference="27" description="reference y_d [m]" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z_d" valueReference="28" description="reference z_d [m]" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dx_d" valueReference="29" description="reference dx_d [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dy_d" valueReference="30" description="reference dy_d [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dz_d" valueReference="31" description="reference dz_d [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ddx_d" valueReference="32" description="reference ddx_d [m/s2]" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ddy_d" valueReference="33" description="reference ddy_d [m/s2]" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ddz_d" valueReference="34" description="reference ddz_d [m/s2]" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="dddx_d" valueReference="35" description="reference dddx_d [m/s3]" causality="input" variability="continuous">
      <Real start="0" unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="dddy_d" valueReference="36" description="reference dddy_d [m/s3]" causality="input" variability="continuous">
      <Real start="0" unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="dddz_d" valueReference="37" description="reference dddz_d [m/s3]" causality="input" variability="continuous">
      <Real start="0" unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="udot" valueReference="38" description="udot, not used [m/s2]" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="vdot" valueReference="39" description="vdot, not used [m/s2]" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rdot" valueReference="40" description="rdot, not used [rad/s2]" causality="input" variability="continuous">
      <Real start="0" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wdot" valueReference="41" description="wdot, not used [m/s2]" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="f_u" valueReference="42" description="f_u, not used [N]" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f_v" valueReference="43" description="f_v, not used [N]" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f_r" valueReference="44" description="f_r, not used [N m]" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f_w" valueReference="45" description="f_w, not used [N]" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_u" valueReference="46" description="tau_u after the limit [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_r" valueReference="47" description="tau_r after the limit [N m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_w" valueReference="48" description="tau_w after the limit [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
