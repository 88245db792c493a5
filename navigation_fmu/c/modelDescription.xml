<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="NavigationFilterC" guid="{b295cb89-3636-54b2-8710-39b4a5a811d7}" generationTool="C against the FMI 2.0 headers (interface: auv_fmi.packaging.c_model)" variableNamingConvention="structured" description="Navigation filter: EKF fusing position fix, depth, heading, gyro, DVL and accelerometers with the vehicle model, in C (same as NavigationFilter)" author="auv-fmi">
  <CoSimulation canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="NavigationFilterC" canNotUseMemoryManagementFunctions="true">
    <SourceFiles>
      <File name="navigationfilter.c"/>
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
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" rad="-1" s="-1"/>
    </Unit>
    <Unit name="N.m.s2/rad2">
      <BaseUnit kg="1" m="2" rad="-2"/>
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
    <ScalarVariable name="m_u" valueReference="0" description="nominal surge mass [kg]" causality="parameter" variability="fixed">
      <Real start="215" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="m_v" valueReference="1" description="nominal sway mass [kg]" causality="parameter" variability="fixed">
      <Real start="265" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="m_r" valueReference="2" description="nominal yaw inertia [kg m2]" causality="parameter" variability="fixed">
      <Real start="80" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="m_w" valueReference="3" description="nominal heave mass [kg]" causality="parameter" variability="fixed">
      <Real start="265" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="k_u" valueReference="4" description="nominal damping k_u [N s/m]" causality="parameter" variability="fixed">
      <Real start="70" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="k_uu" valueReference="5" description="nominal damping k_uu [N s2/m2]" causality="parameter" variability="fixed">
      <Real start="100" unit="N.s2/m2"/>
    </ScalarVariable>
    <ScalarVariable name="k_v" valueReference="6" description="nominal damping k_v [N s/m]" causality="parameter" variability="fixed">
      <Real start="100" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="k_vv" valueReference="7" description="nominal damping k_vv [N s2/m2]" causality="parameter" variability="fixed">
      <Real start="200" unit="N.s2/m2"/>
    </ScalarVariable>
    <ScalarVariable name="k_r" valueReference="8" description="nominal damping k_r [N m s/rad]" causality="parameter" variability="fixed">
      <Real start="100" unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="k_rr" valueReference="9" description="nominal damping k_rr [N m s2/rad2]" causality="parameter" variability="fixed">
      <Real start="100" unit="N.m.s2/rad2"/>
    </ScalarVariable>
    <ScalarVariable name="k_w" valueReference="10" description="nominal damping k_w [N s/m]" causality="parameter" variability="fixed">
      <Real start="100" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="k_ww" valueReference="11" description="nominal damping k_ww [N s2/m2]" causality="parameter" variability="fixed">
      <Real start="200" unit="N.s2/m2"/>
    </ScalarVariable>
    <ScalarVariable name="W" valueReference="12" description="nominal net weight, z down [N]" causality="parameter" variability="fixed">
      <Real start="-5" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="position_noise" valueReference="13" description="position fix noise, 1 sigma: R of x, y [m]" causality="parameter" variability="fixed">
      <Real start="0.05" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="depth_noise" valueReference="14" description="depth noise, 1 sigma: R of z [m]" causality="parameter" variability="fixed">
      <Real start="0.02" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="heading_noise" valueReference="15" description="heading noise, 1 sigma: R of psi [rad]" causality="parameter" variability="fixed">
      <Real start="0.0174532925199433" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate_noise" valueReference="16" description="gyro noise, 1 sigma per sample: R of r [rad/s]" causality="parameter" variability="fixed">
      <Real start="0.001221730476396031" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate_bias" valueReference="17" description="gyro turn-on bias, 1 sigma: initial sigma of b_r [rad/s]" causality="parameter" variability="fixed">
      <Real start="0.008726646259971648" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate_bias_walk" valueReference="18" description="gyro bias random walk, rad/s per square root of a second" causality="parameter" variability="fixed">
      <Real start="4.848136811095361e-06"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_noise" valueReference="19" description="DVL noise, 1 sigma: R of u, v, w [m/s]" causality="parameter" variability="fixed">
      <Real start="0.01" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_noise" valueReference="20" description="accelerometer noise, 1 sigma per sample: R of a_x, a_y, a_z [m/s2]" causality="parameter" variability="fixed">
      <Real start="0.01176798" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="tau_u_max" valueReference="21" description="surge thrust limit, scales the force process noise [N]" causality="parameter" variability="fixed">
      <Real start="500" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_r_max" valueReference="22" description="yaw moment limit, scales the force process noise [N m]" causality="parameter" variability="fixed">
      <Real start="200" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_w_max" valueReference="23" description="heave thrust limit, scales the force process noise [N]" causality="parameter" variability="fixed">
      <Real start="500" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="force_share" valueReference="24" description="random walk of the unmodelled forces' rates per square root of a second, as a share of the thrust limit [1]" causality="parameter" variability="fixed">
      <Real start="0.02" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="force_share0" valueReference="25" description="initial sigma of the unmodelled forces, share of the limit [1]" causality="parameter" variability="fixed">
      <Real start="0.05" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_lag" valueReference="26" description="lag applied to the thrust inputs; 0: they are the delivered thrust [s]" causality="parameter" variability="fixed">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="enabled" valueReference="27" description="run the filter (false: pass the measurements on)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="x_m" valueReference="28" description="measured world x position [m]" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_m" valueReference="29" description="measured world y position [m]" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z_m" valueReference="30" description="measured depth, down [m]" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="psi_m" valueReference="31" description="measured heading, not wrapped [rad]" causality="input" variability="continuous">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u_m" valueReference="32" description="measured surge velocity over ground [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_m" valueReference="33" description="measured sway velocity over ground [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="r_m" valueReference="34" description="measured yaw rate [rad/s]" causality="input" variability="continuous">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="w_m" valueReference="35" description="measured heave velocity [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a_x_m" valueReference="36" description="measured specific force, body x [m/s2]" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_y_m" valueReference="37" description="measured specific force, body y [m/s2]" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="a_z_m" valueReference="38" description="measured specific force, z [m/s2]" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="position_time" valueReference="39" description="time of validity of the position report [s]" causality="input" variability="continuous">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="depth_time" valueReference="40" description="time of validity of the depth report [s]" causality="input" variability="continuous">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="heading_time" valueReference="41" description="time of validity of the heading report [s]" causality="input" variability="continuous">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate_time" valueReference="42" description="time of validity of the yaw-rate report [s]" causality="input" variability="continuous">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_time" valueReference="43" description="time of validity of the velocity report [s]" causality="input" variability="continuous">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_time" valueReference="44" description="time of validity of the acceleration report [s]" causality="input" variability="continuous">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="tau_u" valueReference="45" description="surge thrust, commanded or delivered (thrust_lag) [N]" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_r" valueReference="46" description="yaw moment, commanded or delivered (thrust_lag) [N m]" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_w" valueReference="47" description="heave thrust, commanded or delivered (thrust_lag) [N]" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="48" description="estimated world x position [m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="49" description="estimated world y position [m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="50" description="estimated depth, down [m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="51" description="estimated heading, not wrapped [rad]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="52" description="estimated surge velocity over ground [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="53" description="estimated sway velocity over ground [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="54" description="estimated yaw rate [rad/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="55" description="estimated heave velocity [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="sd_x" valueReference="56" description="standard deviation of the x estimate [m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sd_y" valueReference="57" description="standard deviation of the y estimate [m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sd_z" valueReference="58" description="standard deviation of the z estimate [m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sd_psi" valueReference="59" description="standard deviation of the psi estimate [rad]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sd_u" valueReference="60" description="standard deviation of the u estimate [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="sd_v" valueReference="61" description="standard deviation of the v estimate [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="sd_r" valueReference="62" description="standard deviation of the r estimate [rad/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="sd_w" valueReference="63" description="standard deviation of the w estimate [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="b_r" valueReference="64" description="estimated gyro bias [rad/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="f_u" valueReference="65" description="estimated unmodelled surge force [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f_v" valueReference="66" description="estimated unmodelled sway force [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f_r" valueReference="67" description="estimated unmodelled yaw moment [N m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f_w" valueReference="68" description="estimated unmodelled heave force [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="udot" valueReference="69" description="estimated surge acceleration, eqs (3)-(4) at the estimate [m/s2]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="vdot" valueReference="70" description="estimated sway acceleration, eqs (3)-(4) at the estimate [m/s2]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rdot" valueReference="71" description="estimated yaw acceleration, eqs (3)-(4) at the estimate [rad/s2]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wdot" valueReference="72" description="estimated heave acceleration, eqs (3)-(4) at the estimate [m/s2]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="sd_udot" valueReference="73" description="standard deviation of the udot estimate [m/s2]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="sd_vdot" valueReference="74" description="standard deviation of the vdot estimate [m/s2]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="sd_rdot" valueReference="75" description="standard deviation of the rdot estimate [rad/s2]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="sd_wdot" valueReference="76" description="standard deviation of the wdot estimate [m/s2]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="sd_f_u" valueReference="77" description="standard deviation of the f_u estimate [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="sd_f_v" valueReference="78" description="standard deviation of the f_v estimate [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="sd_f_r" valueReference="79" description="standard deviation of the f_r estimate [N m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="sd_f_w" valueReference="80" description="standard deviation of the f_w estimate [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
