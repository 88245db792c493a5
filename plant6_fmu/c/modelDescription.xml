<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="AUVPlant6C" guid="{11969114-4f6f-55b0-8578-64166543bea9}" generationTool="C against the FMI 2.0 headers (interface: auv_fmi.packaging.c_model)" variableNamingConvention="structured" description="6-DOF underwater vehicle (Fossen's vectorial model), a body wrench in, in C (same as AUVPlant6)" author="auv-fmi">
  <CoSimulation canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="AUVPlant6C" canNotUseMemoryManagementFunctions="true">
    <SourceFiles>
      <File name="auvplant6.c"/>
    </SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="N.m.s2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.s2/m2">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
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
    <Unit name="m3">
      <BaseUnit m="3"/>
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
    <ScalarVariable name="m" valueReference="0" description="m [kg] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="13.5" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="volume" valueReference="1" description="volume [m3] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="0.0134" unit="m3"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="2" description="rho [kg/m3] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="1000" unit="kg/m3"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="3" description="g [m/s2] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="9.82" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x_g" valueReference="4" description="x_g [m] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_g" valueReference="5" description="y_g [m] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z_g" valueReference="6" description="z_g [m] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_b" valueReference="7" description="x_b [m] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_b" valueReference="8" description="y_b [m] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z_b" valueReference="9" description="z_b [m] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="-0.01" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="I_x" valueReference="10" description="I_x [kg m2] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="0.26" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="I_y" valueReference="11" description="I_y [kg m2] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="0.23" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="I_z" valueReference="12" description="I_z [kg m2] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="0.37" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="X_udot" valueReference="13" description="X_udot [kg] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="-6.36" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Y_vdot" valueReference="14" description="Y_vdot [kg] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="-7.12" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Z_wdot" valueReference="15" description="Z_wdot [kg] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="-18.68" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="K_pdot" valueReference="16" description="K_pdot [kg m2] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="-0.189" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="M_qdot" valueReference="17" description="M_qdot [kg m2] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="-0.135" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="N_rdot" valueReference="18" description="N_rdot [kg m2] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="-0.222" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="X_u" valueReference="19" description="X_u [N s/m] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="-13.7" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="Y_v" valueReference="20" description="Y_v [N s/m] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="0" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="Z_w" valueReference="21" description="Z_w [N s/m] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="-33" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="K_p" valueReference="22" description="K_p [N m s] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="0" unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="M_q" valueReference="23" description="M_q [N m s] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="-0.8" unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="N_r" valueReference="24" description="N_r [N m s] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="0" unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="X_uu" valueReference="25" description="X_uu [N s2/m2] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="-141" unit="N.s2/m2"/>
    </ScalarVariable>
    <ScalarVariable name="Y_vv" valueReference="26" description="Y_vv [N s2/m2] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="-217" unit="N.s2/m2"/>
    </ScalarVariable>
    <ScalarVariable name="Z_ww" valueReference="27" description="Z_ww [N s2/m2] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="-190" unit="N.s2/m2"/>
    </ScalarVariable>
    <ScalarVariable name="K_pp" valueReference="28" description="K_pp [N m s2] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="-1.19" unit="N.m.s2"/>
    </ScalarVariable>
    <ScalarVariable name="M_qq" valueReference="29" description="M_qq [N m s2] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="-0.47" unit="N.m.s2"/>
    </ScalarVariable>
    <ScalarVariable name="N_rr" valueReference="30" description="N_rr [N m s2] (Fossen's notation)" causality="parameter" variability="fixed">
      <Real start="-1.5" unit="N.m.s2"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="31" description="initial NED x position [m]" causality="parameter" variability="fixed">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y0" valueReference="32" description="initial NED y position [m]" causality="parameter" variability="fixed">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z0" valueReference="33" description="initial depth, positive down [m]" causality="parameter" variability="fixed">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="phi0" valueReference="34" description="initial roll [rad]" causality="parameter" variability="fixed">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta0" valueReference="35" description="initial pitch [rad]" causality="parameter" variability="fixed">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="psi0" valueReference="36" description="initial heading [rad], not wrapped" causality="parameter" variability="fixed">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u0" valueReference="37" description="initial surge velocity [m/s]" causality="parameter" variability="fixed">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v0" valueReference="38" description="initial sway velocity [m/s]" causality="parameter" variability="fixed">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="w0" valueReference="39" description="initial heave velocity [m/s]" causality="parameter" variability="fixed">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="p0" valueReference="40" description="initial roll rate [rad/s]" causality="parameter" variability="fixed">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="q0" valueReference="41" description="initial pitch rate [rad/s]" causality="parameter" variability="fixed">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="r0" valueReference="42" description="initial yaw rate [rad/s]" causality="parameter" variability="fixed">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="h_max" valueReference="43" description="largest internal RK4 step [s]" causality="parameter" variability="fixed">
      <Real start="0.001" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="tau_u" valueReference="44" description="body force X, surge [N]" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_v" valueReference="45" description="body force Y, sway [N]" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_w" valueReference="46" description="body force Z, heave, down [N]" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_p" valueReference="47" description="body moment K, roll [N m]" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_q" valueReference="48" description="body moment M, pitch [N m]" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_r" valueReference="49" description="body moment N, yaw [N m]" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="current_x" valueReference="50" description="ocean current velocity, NED x [m/s]; the damping and the added mass act on the velocity relative to the water" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="current_y" valueReference="51" description="ocean current velocity, NED y [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="current_z" valueReference="52" description="ocean current velocity, NED z, down [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="53" description="NED x position [m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="54" description="NED y position [m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="55" description="depth, positive down [m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="56" description="heading [rad], not wrapped" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="57" description="surge velocity [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="58" description="sway velocity [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="59" description="yaw rate [rad/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="60" description="heave velocity [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="udot" valueReference="61" description="du/dt [m/s2] at the end of the step" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="vdot" valueReference="62" description="dv/dt [m/s2] at the end of the step" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rdot" valueReference="63" description="dr/dt [rad/s2] at the end of the step" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wdot" valueReference="64" description="dw/dt [m/s2] at the end of the step" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="65" description="roll [rad]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="66" description="pitch [rad]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="p" valueReference="67" description="roll rate [rad/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="q" valueReference="68" description="pitch rate [rad/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
