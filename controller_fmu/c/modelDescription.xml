<?xml version='1.0' encoding='UTF-8'?>
<fmiModelDescription fmiVersion="2.0" modelName="ARCControllerC" guid="{be619b1e-b1bb-5eec-bbd1-ff3b67c406e3}" generationTool="C against the FMI 2.0 headers (interface: auv_fmi.packaging.c_model)" variableNamingConvention="structured" description="ARC + backstepping trajectory tracking for an underactuated 4-DOF AUV, in C (same controller, ports and parameters as ARCController)" author="auv-fmi">
  <CoSimulation canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" modelIdentifier="ARCControllerC" canNotUseMemoryManagementFunctions="true">
    <SourceFiles>
      <File name="arccontroller.c"/>
    </SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/m/s">
      <BaseUnit m="-1"/>
    </Unit>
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
    <Unit name="N.m.s2/rad2">
      <BaseUnit kg="1" m="2" rad="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" rad="-1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.s2/m2">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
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
    <ScalarVariable name="k_rho" valueReference="0" description="position-loop gain of rho_e, eqs (13), (19) [1/s]" causality="parameter" variability="fixed">
      <Real start="1.5" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="k_gamma" valueReference="1" description="course-loop gain of gamma_e, eqs (14), (20) [1/s]" causality="parameter" variability="fixed">
      <Real start="2" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="k_z" valueReference="2" description="depth-loop gain of z_e, eq (15) [1/s]" causality="parameter" variability="fixed">
      <Real start="5" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="k_us1" valueReference="3" description="surge linear feedback k_us1, eq (41) [N s/m]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="k_rs1" valueReference="4" description="yaw linear feedback k_rs1, eq (41) [N m s/rad]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="k_ws1" valueReference="5" description="heave linear feedback k_ws1, eq (41) [N s/m]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="k_ub" valueReference="6" description="surge backstepping gain on x_eb, eq (44) [N/m]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="k_rb" valueReference="7" description="yaw backstepping gain on gamma_e, eq (45) [N m/rad]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N.m/rad"/>
    </ScalarVariable>
    <ScalarVariable name="k_wb" valueReference="8" description="heave backstepping gain on z_e, eq (46) [N/m]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="eps_u" valueReference="9" description="robust-term accuracy eps_u, eqs (42)-(43) [W]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="eps_r" valueReference="10" description="robust-term accuracy eps_r, eqs (42)-(43) [W]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="eps_w" valueReference="11" description="robust-term accuracy eps_w, eqs (42)-(43) [W]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bound_u" valueReference="12" description="bound on |Delta_u| in h_u, eq (43) [N]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bound_r" valueReference="13" description="bound on |Delta_r| in h_r, eq (43) [N m]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bound_w" valueReference="14" description="bound on |Delta_w| in h_w, eq (43) [N]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="slope_cap_u" valueReference="15" description="robust slope limit, fraction of m_u_min / h (sampling limit) [1]" causality="parameter" variability="fixed">
      <Real start="0.5" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="slope_cap_r" valueReference="16" description="robust slope limit, fraction of m_r_min / h (sampling limit) [1]" causality="parameter" variability="fixed">
      <Real start="0.5" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="slope_cap_w" valueReference="17" description="robust slope limit, fraction of m_w_min / h (sampling limit) [1]" causality="parameter" variability="fixed">
      <Real start="1" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="switch_distance" valueReference="18" description="distance scale d0 of the soft switch tanh((d/d0)^2) [m]" causality="parameter" variability="fixed">
      <Real start="2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="lookahead" valueReference="19" description="look-ahead distance of the cross-track term atan(e_c / Delta) [m]" causality="parameter" variability="fixed">
      <Real start="1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="speed_scale" valueReference="20" description="speed scale of the sideslip and path-rate regularisation [m/s]" causality="parameter" variability="fixed">
      <Real start="0.05" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_eb_scale" valueReference="21" description="regularisation of 1/x_eb in eq (13) [m]" causality="parameter" variability="fixed">
      <Real start="0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="los_distance_min" valueReference="22" description="distance floor of the line-of-sight rate, eq (14) [m]" causality="parameter" variability="fixed">
      <Real start="0.05" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_u_min" valueReference="23" description="lower bound of the surge virtual control [m/s]" causality="parameter" variability="fixed">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_u_max" valueReference="24" description="upper bound of the surge virtual control [m/s]" causality="parameter" variability="fixed">
      <Real start="1.5" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_r_max" valueReference="25" description="bound of the yaw-rate virtual control [rad/s]" causality="parameter" variability="fixed">
      <Real start="1.5" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_w_max" valueReference="26" description="bound of the heave virtual control [m/s]" causality="parameter" variability="fixed">
      <Real start="1" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="filter_omega" valueReference="27" description="natural frequency of the command filters giving alphadot [rad/s]" causality="parameter" variability="fixed">
      <Real start="60" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="filter_zeta" valueReference="28" description="damping ratio of the command filters [1]" causality="parameter" variability="fixed">
      <Real start="1" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="tau_f" valueReference="29" description="time constant of H_f(s) = 1/(tau_f s + 1), eq (24) [s]" causality="parameter" variability="fixed">
      <Real start="0.2" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="mu" valueReference="30" description="RLS forgetting factor, eq (30) [1/s]" causality="parameter" variability="fixed">
      <Real start="0" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="kappa" valueReference="31" description="RLS normalisation, eqs (29)-(30) [1]" causality="parameter" variability="fixed">
      <Real start="0.1" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="lambda_M" valueReference="32" description="covariance frozen when lambda_max(Gamma) exceeds this, eq (30) [1]" causality="parameter" variability="fixed">
      <Real start="1000" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="course_authority" valueReference="33" description="least direct gain of the yaw rate on the steered angle [1]" causality="parameter" variability="fixed">
      <Real start="0.15" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="alos_gain" valueReference="34" description="gain of the ALOS crab-angle integral [1/m/s]" causality="parameter" variability="fixed">
      <Real start="0.02" unit="1/m/s"/>
    </ScalarVariable>
    <ScalarVariable name="crab_max" valueReference="35" description="bound of the crab angle and of its ALOS integral [rad]" causality="parameter" variability="fixed">
      <Real start="1" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="crab_filter_share" valueReference="36" description="bandwidth of the sideslip low-pass as a share of the course zero a / (m_u / m_v - 1) [1]" causality="parameter" variability="fixed">
      <Real start="0.3" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="crab_filter_max" valueReference="37" description="bandwidth of the sideslip low-pass without such a zero [rad/s]" causality="parameter" variability="fixed">
      <Real start="0.5" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="crab_zero_damping" valueReference="38" description="least damping ratio of the linearised zeros from the yaw rate to the steered angle; bounds the sideslip low-pass [1]" causality="parameter" variability="fixed">
      <Real start="0.5" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="munk_share" valueReference="39" description="share of tau_r_max that the Munk moment (m_u - m_v) u v may take in the approach stage, which bounds its speed; 0: no bound [1]" causality="parameter" variability="fixed">
      <Real start="0.5" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_lag" valueReference="40" description="time constant of the thrusters' first-order lag; 0: instant thrust [s]" causality="parameter" variability="fixed">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="input_delay" valueReference="41" description="delay of the measurements: sensor latency, one period under Jacobi [s]" causality="parameter" variability="fixed">
      <Real start="0" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="phase_budget" valueReference="42" description="phase that sampling, delay and thrust lag may take from each loop at its bandwidth; sets the bandwidth limit [rad]" causality="parameter" variability="fixed">
      <Real start="0.349" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="position_noise" valueReference="43" description="noise (1 sigma) of the x, y inputs; 0: exact [m]" causality="parameter" variability="fixed">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="depth_noise" valueReference="44" description="noise (1 sigma) of the z input; 0: exact [m]" causality="parameter" variability="fixed">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="heading_noise" valueReference="45" description="noise (1 sigma) of the psi input; 0: exact [rad]" causality="parameter" variability="fixed">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate_noise" valueReference="46" description="noise (1 sigma) of the r input; 0: exact [rad/s]" causality="parameter" variability="fixed">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_noise" valueReference="47" description="noise (1 sigma) of the u, v, w inputs; 0: exact [m/s]" causality="parameter" variability="fixed">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_inputs" valueReference="48" description="the inputs udot, vdot, rdot, wdot are connected (a navigation filter's estimates or the plant's accelerations): the sideslip rate and the velocities' conditioning use them; false: ignored" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="force_inputs" valueReference="49" description="the inputs f_u, f_v, f_r, f_w are connected (a navigation filter's unmodelled forces): the crab angle's sway force is f_v, and the forces beyond the adapted constant ones are fed forward in surge and heave; false: ignored" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="sideslip_rate_share" valueReference="50" description="share of the sideslip rate fed forward in the yaw-rate virtual control when acceleration_inputs (1: eqs (14), (20)) [1]" causality="parameter" variability="fixed">
      <Real start="0.5" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="force_filter" valueReference="51" description="bandwidth of the low-pass on the sway force of the crab angle when acceleration_inputs [rad/s]" causality="parameter" variability="fixed">
      <Real start="0.5" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="m_u" valueReference="52" description="nominal surge mass, with added mass [kg]" causality="parameter" variability="fixed">
      <Real start="215" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="m_v" valueReference="53" description="nominal sway mass, with added mass [kg]" causality="parameter" variability="fixed">
      <Real start="265" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="m_r" valueReference="54" description="nominal yaw inertia, with added inertia [kg m2]" causality="parameter" variability="fixed">
      <Real start="80" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="m_w" valueReference="55" description="nominal heave mass, with added mass [kg]" causality="parameter" variability="fixed">
      <Real start="265" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="W" valueReference="56" description="nominal net weight, z down [N]" causality="parameter" variability="fixed">
      <Real start="-5" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="k_u" valueReference="57" description="known linear surge damping [N s/m]" causality="parameter" variability="fixed">
      <Real start="70" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="k_uu" valueReference="58" description="known quadratic surge damping [N s2/m2]" causality="parameter" variability="fixed">
      <Real start="100" unit="N.s2/m2"/>
    </ScalarVariable>
    <ScalarVariable name="k_v" valueReference="59" description="known linear sway damping [N s/m]" causality="parameter" variability="fixed">
      <Real start="100" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="k_vv" valueReference="60" description="known quadratic sway damping [N s2/m2]" causality="parameter" variability="fixed">
      <Real start="200" unit="N.s2/m2"/>
    </ScalarVariable>
    <ScalarVariable name="k_r" valueReference="61" description="known linear yaw damping [N m s/rad]" causality="parameter" variability="fixed">
      <Real start="100" unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="k_rr" valueReference="62" description="known quadratic yaw damping [N m s2/rad2]" causality="parameter" variability="fixed">
      <Real start="100" unit="N.m.s2/rad2"/>
    </ScalarVariable>
    <ScalarVariable name="k_w" valueReference="63" description="known linear heave damping [N s/m]" causality="parameter" variability="fixed">
      <Real start="100" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="k_ww" valueReference="64" description="known quadratic heave damping [N s2/m2]" causality="parameter" variability="fixed">
      <Real start="200" unit="N.s2/m2"/>
    </ScalarVariable>
    <ScalarVariable name="tau_u_max" valueReference="65" description="surge thrust limit [N]" causality="parameter" variability="fixed">
      <Real start="500" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_r_max" valueReference="66" description="yaw moment limit [N m]" causality="parameter" variability="fixed">
      <Real start="200" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_w_max" valueReference="67" description="heave thrust limit [N]" causality="parameter" variability="fixed">
      <Real start="500" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="current_max" valueReference="68" description="the largest ocean current it must hold: widens the derived bounds of sigma_u, sigma_v by its drag; 0: none [m/s]" causality="parameter" variability="fixed">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="adaptation" valueReference="69" description="run the RLS adaptation (false freezes theta_hat)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="robust" valueReference="70" description="use the robust term tau_is2" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="cross_track" valueReference="71" description="add the line-of-sight cross-track term (false: the paper as printed)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="crab_compensation" valueReference="72" description="steer the heading with the crab angle compensated (false: the paper's course law through r)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="m_u_hat0" valueReference="73" description="initial estimate of m_u [kg]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="m_u_min" valueReference="74" description="lower bound of m_u [kg]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="m_u_max" valueReference="75" description="upper bound of m_u [kg]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Gamma0_m_u" valueReference="76" description="initial RLS covariance entry for m_u [1]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="m_v_hat0" valueReference="77" description="initial estimate of m_v [kg]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="m_v_min" valueReference="78" description="lower bound of m_v [kg]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="m_v_max" valueReference="79" description="upper bound of m_v [kg]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Gamma0_m_v" valueReference="80" description="initial RLS covariance entry for m_v [1]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="m_r_hat0" valueReference="81" description="initial estimate of m_r [kg m2]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="m_r_min" valueReference="82" description="lower bound of m_r [kg m2]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="m_r_max" valueReference="83" description="upper bound of m_r [kg m2]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="Gamma0_m_r" valueReference="84" description="initial RLS covariance entry for m_r [1]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="m_w_hat0" valueReference="85" description="initial estimate of m_w [kg]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="m_w_min" valueReference="86" description="lower bound of m_w [kg]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="m_w_max" valueReference="87" description="upper bound of m_w [kg]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="Gamma0_m_w" valueReference="88" description="initial RLS covariance entry for m_w [1]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="W_hat0" valueReference="89" description="initial estimate of W [N]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="W_min" valueReference="90" description="lower bound of W [N]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="W_max" valueReference="91" description="upper bound of W [N]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="Gamma0_W" valueReference="92" description="initial RLS covariance entry for W [1]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_u_hat0" valueReference="93" description="initial estimate of sigma_u [N]" causality="parameter" variability="fixed">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_u_min" valueReference="94" description="lower bound of sigma_u [N]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_u_max" valueReference="95" description="upper bound of sigma_u [N]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="Gamma0_sigma_u" valueReference="96" description="initial RLS covariance entry for sigma_u [1]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_v_hat0" valueReference="97" description="initial estimate of sigma_v [N]" causality="parameter" variability="fixed">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_v_min" valueReference="98" description="lower bound of sigma_v [N]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_v_max" valueReference="99" description="upper bound of sigma_v [N]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="Gamma0_sigma_v" valueReference="100" description="initial RLS covariance entry for sigma_v [1]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_r_hat0" valueReference="101" description="initial estimate of sigma_r [N m]" causality="parameter" variability="fixed">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_r_min" valueReference="102" description="lower bound of sigma_r [N m]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_r_max" valueReference="103" description="upper bound of sigma_r [N m]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="Gamma0_sigma_r" valueReference="104" description="initial RLS covariance entry for sigma_r [1]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_w_hat0" valueReference="105" description="initial estimate of sigma_w [N]" causality="parameter" variability="fixed">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_w_min" valueReference="106" description="lower bound of sigma_w [N]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_w_max" valueReference="107" description="upper bound of sigma_w [N]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="Gamma0_sigma_w" valueReference="108" description="initial RLS covariance entry for sigma_w [1]; 0: derived from the vehicle" causality="parameter" variability="fixed">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="109" description="plant x [m]" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="110" description="plant y [m]" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="111" description="plant depth, down [m]" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="112" description="plant heading [rad]" causality="input" variability="continuous">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="113" description="plant surge velocity [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="114" description="plant sway velocity [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="115" description="plant yaw rate [rad/s]" causality="input" variability="continuous">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="116" description="plant heave velocity [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_d" valueReference="117" description="reference x_d [m]" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_d" valueReference="118" description="reference y_d [m]" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z_d" valueReference="119" description="reference z_d [m]" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dx_d" valueReference="120" description="reference dx_d [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dy_d" valueReference="121" description="reference dy_d [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dz_d" valueReference="122" description="reference dz_d [m/s]" causality="input" variability="continuous">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ddx_d" valueReference="123" description="reference ddx_d [m/s2]" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ddy_d" valueReference="124" description="reference ddy_d [m/s2]" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ddz_d" valueReference="125" description="reference ddz_d [m/s2]" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="dddx_d" valueReference="126" description="reference dddx_d [m/s3]" causality="input" variability="continuous">
      <Real start="0" unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="dddy_d" valueReference="127" description="reference dddy_d [m/s3]" causality="input" variability="continuous">
      <Real start="0" unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="dddz_d" valueReference="128" description="reference dddz_d [m/s3]" causality="input" variability="continuous">
      <Real start="0" unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="udot" valueReference="129" description="surge acceleration, used if acceleration_inputs [m/s2]" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="vdot" valueReference="130" description="sway acceleration, used if acceleration_inputs [m/s2]" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rdot" valueReference="131" description="yaw acceleration, used if acceleration_inputs [rad/s2]" causality="input" variability="continuous">
      <Real start="0" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wdot" valueReference="132" description="heave acceleration, used if acceleration_inputs [m/s2]" causality="input" variability="continuous">
      <Real start="0" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="f_u" valueReference="133" description="unmodelled surge force (a navigation filter's), used if force_inputs [N]" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f_v" valueReference="134" description="unmodelled sway force (a navigation filter's), used if force_inputs [N]" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="f_r" valueReference="135" description="unmodelled yaw moment (a navigation filter's), used if force_inputs [N m]" causality="input" variability="continuous">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f_w" valueReference="136" description="unmodelled heave force (a navigation filter's), used if force_inputs [N]" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_u" valueReference="137" description="surge thrust, after the limit [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tau_r" valueReference="138" description="yaw moment, after the limit [N m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau_w" valueReference="139" description="heave thrust, after the limit [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="m_u_hat" valueReference="140" description="estimate of m_u [kg]" causality="output" variability="continuous" initial="exact">
      <Real start="150.5" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="m_v_hat" valueReference="141" description="estimate of m_v [kg]" causality="output" variability="continuous" initial="exact">
      <Real start="185.5" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="m_r_hat" valueReference="142" description="estimate of m_r [kg m2]" causality="output" variability="continuous" initial="exact">
      <Real start="56" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="m_w_hat" valueReference="143" description="estimate of m_w [kg]" causality="output" variability="continuous" initial="exact">
      <Real start="185.5" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="W_hat" valueReference="144" description="estimate of W [N]" causality="output" variability="continuous" initial="exact">
      <Real start="-5" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_u_hat" valueReference="145" description="estimate of sigma_u [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_v_hat" valueReference="146" description="estimate of sigma_v [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_r_hat" valueReference="147" description="estimate of sigma_r [N m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_w_hat" valueReference="148" description="estimate of sigma_w [N]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stage" valueReference="149" description="soft-switch weight: 1 approaching, 0 tracking [1]" causality="output" variability="continuous" initial="exact">
      <Real start="1" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="rho_e" valueReference="150" description="distance error rho_e, blended eqs (5), (8) [m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="gamma_e" valueReference="151" description="course error gamma_e, blended eqs (6), (9) [rad]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="z_e" valueReference="152" description="depth error z_e, eq (7) [m]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="e_u" valueReference="153" description="surge speed error, eq (10) [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="e_r" valueReference="154" description="yaw-rate error, eq (11) [rad/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="e_w" valueReference="155" description="heave speed error, eq (12) [m/s]" causality="output" variability="continuous" initial="exact">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
