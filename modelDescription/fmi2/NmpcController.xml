<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="NmpcController" guid="{6e79fae4-68a0-d674-650f-8856c3125059}" description="Seed 003&apos;s NMPC for the TiltingQuadrotor: the virtual wrench over a 20-stage horizon of the seed&apos;s rigid-body model minimizes the tracking errors (e_R, e_omega as in the tilting law) and the wrench, with the rotor bounds through the pseudo-inverse allocation; PANOC, warm-started; the holocopter law as fallback" generationTool="quadfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="NmpcController" completedIntegratorStepNotNeeded="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="NmpcController" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="N.s2/rad2">
      <BaseUnit kg="1" m="1" rad="-2"/>
    </Unit>
    <Unit name="N.m.s2/rad2">
      <BaseUnit kg="1" m="2" rad="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="1/m2">
      <BaseUnit m="-2"/>
    </Unit>
    <Unit name="s2/m2">
      <BaseUnit m="-2" s="2"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="s2">
      <BaseUnit s="2"/>
    </Unit>
    <Unit name="1/N2">
      <BaseUnit kg="-2" m="-2" s="4"/>
    </Unit>
    <Unit name="1/(N.m)2">
      <BaseUnit kg="-2" m="-4" s="4"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes, initialization and event handling"/>
    <Category name="logStatusWarning" description="Calls that return Warning"/>
    <Category name="logStatusError" description="Calls that return Error or Fatal, with the reason"/>
    <Category name="logAll" description="Every call, with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-8" stepSize="0.002"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="internal_step" valueReference="1" description="Co-Simulation: fixed step of the internal RK4 solver (ignored in Model Exchange, and by sampled models, which step at their sample period)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="0.1" start="0.001"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="mass" valueReference="2" description="Vehicle mass (TiltingQuadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="g" valueReference="3" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" max="100.0" start="9.80665"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="Ixx" valueReference="4" description="Inertia about body x (TiltingQuadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000.0" start="0.029125"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="Iyy" valueReference="5" description="Inertia about body y (TiltingQuadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000.0" start="0.029125"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="Izz" valueReference="6" description="Inertia about body z (TiltingQuadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000.0" start="0.055225"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="arm_length" valueReference="7" description="Arm length l (TiltingQuadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10.0" start="0.255"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="k_f" valueReference="8" description="Rotor thrust coefficient (TiltingQuadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/rad2" min="1e-12" max="1.0" start="5.84e-6"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="k_m" valueReference="9" description="Rotor drag-torque coefficient (TiltingQuadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2/rad2" min="0.0" max="1.0" start="3.5039999999999996e-7"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="w_min" valueReference="10" description="Minimum rotor speed command (TiltingQuadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="w_max" valueReference="11" description="Maximum rotor speed command (TiltingQuadrotor default); must exceed w_min" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" max="100000.0" start="1100.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="tilt_max" valueReference="12" description="Tilt command bound (TiltingQuadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1.5" start="0.7853981633974483"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="rotor_1_clockwise" valueReference="13" description="Rotors 1 and 2 spin clockwise seen from above, 3 and 4 counter-clockwise; false: the other way round; must be the plant&apos;s" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="drag_x" valueReference="14" description="Prediction model: translational drag A_T along body x (TiltingQuadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000.0" start="0.25"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="drag_y" valueReference="15" description="Prediction model: translational drag A_T along body y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000.0" start="0.25"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="drag_z" valueReference="16" description="Prediction model: translational drag A_T along body z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="rot_drag_x" valueReference="17" description="Prediction model: rotational drag A_R about body x (TiltingQuadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" min="0.0" max="1000.0" start="0.002"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="rot_drag_y" valueReference="18" description="Prediction model: rotational drag A_R about body y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" min="0.0" max="1000.0" start="0.002"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="rot_drag_z" valueReference="19" description="Prediction model: rotational drag A_R about body z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" min="0.0" max="1000.0" start="0.002"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="sample_period" valueReference="20" description="The NMPC solves every sample_period (CS and ME), which is also its stage length: the horizon is 20 stages" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.001" max="1.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="nmpc_q_p" valueReference="21" description="Stage weight q_p on the position error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m2" min="0.0" max="100000000.0" start="400.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="nmpc_q_v" valueReference="22" description="Stage weight q_v on the velocity error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2/m2" min="0.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="nmpc_q_R" valueReference="23" description="Stage weight q_R on |e_R|^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="100000000.0" start="400.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="nmpc_q_omega" valueReference="24" description="Stage weight q_omega on |e_omega|^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s2" min="0.0" max="100000000.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="nmpc_r_f" valueReference="25" description="Input weight r_f on |f - f_d|^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/N2" min="1e-9" max="100000000.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="nmpc_r_tau" valueReference="26" description="Input weight r_tau on |tau - tau_d|^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/(N.m)2" min="1e-9" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="nmpc_terminal" valueReference="27" description="Terminal multiplier w_N of the last stage&apos;s state weights (1: the seed&apos;s Phi = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="1000000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="nmpc_penalty" valueReference="28" description="Penalty rho on the squared excess of the allocation bounds (rotor force over k_f w_max^2 as a fraction of it, and so on)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1000000000000.0" start="10000.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="nmpc_tolerance" valueReference="29" description="PANOC&apos;s tolerance on its fixed-point residual |u - T(u)| (u: the wrench over m g for the force, over J_max x 1 rad/s2 for the torque; T: its projected gradient step of length 0.95 / L, L its Lipschitz estimate of the gradient, which the penalty raises)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-12" max="1.0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="nmpc_max_iterations" valueReference="30" description="PANOC&apos;s iteration budget per solve: a solve that has not converged within it falls back to the holocopter law (Warning)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1.0" max="1000.0" start="200.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="holo_kp_xy" valueReference="31" description="Horizontal position gain K_p / m (a 3 rad/s loop: translation needs no tilt of the body here)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" max="10000.0" start="9.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="holo_kp_z" valueReference="32" description="Vertical position gain K_p / m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" max="10000.0" start="9.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="holo_kv_xy" valueReference="33" description="Horizontal velocity gain K_v / m (0.9 damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="10000.0" start="5.4"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="holo_kv_z" valueReference="34" description="Vertical velocity gain K_v / m (0.9 damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="10000.0" start="5.4"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="holo_kR_xy" valueReference="35" description="Roll/pitch attitude gain K_R / J (a 12 rad/s loop)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" max="1000000.0" start="144.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="holo_kR_z" valueReference="36" description="Yaw attitude gain K_R / J (6 rad/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" max="1000000.0" start="36.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="holo_kOmega_xy" valueReference="37" description="Roll/pitch rate gain K_Omega / J (0.9 damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="100000.0" start="21.6"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="holo_kOmega_z" valueReference="38" description="Yaw rate gain K_Omega / J (0.9 damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="100000.0" start="10.8"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="ref_x" valueReference="39" description="Reference position, world ENU x (east); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="ref_y" valueReference="40" description="Reference position, world ENU y (north); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="ref_z" valueReference="41" description="Reference position, world ENU z (up); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="ref_vx" valueReference="42" description="Reference velocity, world ENU x; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="ref_vy" valueReference="43" description="Reference velocity, world ENU y; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="ref_vz" valueReference="44" description="Reference velocity, world ENU z; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="ref_ax" valueReference="45" description="Reference acceleration (feed-forward), world ENU x; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="ref_ay" valueReference="46" description="Reference acceleration (feed-forward), world ENU y; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="ref_az" valueReference="47" description="Reference acceleration (feed-forward), world ENU z; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="ref_jx" valueReference="48" description="Reference jerk, world ENU x (optional: leave 0 when the source has none); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="ref_jy" valueReference="49" description="Reference jerk, world ENU y (optional: leave 0 when the source has none); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="ref_jz" valueReference="50" description="Reference jerk, world ENU z (optional: leave 0 when the source has none); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="ref_yaw" valueReference="51" description="Reference heading: the ZYX yaw, counter-clockwise from world x (east) seen from above; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="ref_yaw_rate" valueReference="52" description="Rate of ref_yaw; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="ref_yaw_acc" valueReference="53" description="Second derivative of ref_yaw; from MissionTrajectory.ref_yaw_acc (0 when the source has none)" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="ref_roll" valueReference="54" description="Reference roll (ZYX, world ENU to body FLU); from MissionTrajectory.ref_roll" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="ref_roll_rate" valueReference="55" description="Rate of ref_roll" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="ref_roll_acc" valueReference="56" description="Second derivative of ref_roll" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="ref_pitch" valueReference="57" description="Reference pitch (ZYX, world ENU to body FLU); from MissionTrajectory.ref_pitch" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="ref_pitch_rate" valueReference="58" description="Rate of ref_pitch" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="ref_pitch_acc" valueReference="59" description="Second derivative of ref_pitch" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="x" valueReference="60" description="Vehicle position, world ENU x (east) (TiltingQuadrotor.x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="y" valueReference="61" description="Vehicle position, world ENU y (north) (TiltingQuadrotor.y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="z" valueReference="62" description="Vehicle position, world ENU z (up) (TiltingQuadrotor.z)" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="vx" valueReference="63" description="Vehicle velocity, world ENU x (TiltingQuadrotor.vx)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="vy" valueReference="64" description="Vehicle velocity, world ENU y (TiltingQuadrotor.vy)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="vz" valueReference="65" description="Vehicle velocity, world ENU z (TiltingQuadrotor.vz)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="qw" valueReference="66" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component w (TiltingQuadrotor.qw)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="qx" valueReference="67" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component x (TiltingQuadrotor.qx)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="qy" valueReference="68" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component y (TiltingQuadrotor.qy)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="qz" valueReference="69" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component z (TiltingQuadrotor.qz)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="p" valueReference="70" description="Angular rate about body FLU x (forward, roll rate), in the body frame (TiltingQuadrotor.p)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="q" valueReference="71" description="Angular rate about body FLU y (left, pitch rate), in the body frame (TiltingQuadrotor.q)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="r" valueReference="72" description="Angular rate about body FLU z (up, yaw rate), in the body frame (TiltingQuadrotor.r)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="rotor_speed_cmd_1" valueReference="73" description="Speed command of rotor 1: right arm (0, -l, 0) body FLU, tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins clockwise seen from above unless rotor_1_clockwise is false (the TiltingQuadrotor&apos;s rotor numbering); the plan&apos;s first wrench allocated, held between samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="rotor_speed_cmd_2" valueReference="74" description="Speed command of rotor 2: left arm (0, +l, 0), tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins as rotor 1 (the TiltingQuadrotor&apos;s rotor numbering); the plan&apos;s first wrench allocated, held between samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="rotor_speed_cmd_3" valueReference="75" description="Speed command of rotor 3: front arm (+l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins against rotor 1 (the TiltingQuadrotor&apos;s rotor numbering); the plan&apos;s first wrench allocated, held between samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="rotor_speed_cmd_4" valueReference="76" description="Speed command of rotor 4: back arm (-l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins as rotor 3 (the TiltingQuadrotor&apos;s rotor numbering); the plan&apos;s first wrench allocated, held between samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="tilt_cmd_1" valueReference="77" description="Tilt command of rotor 1: right arm (0, -l, 0) body FLU, tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins clockwise seen from above unless rotor_1_clockwise is false (the TiltingQuadrotor&apos;s rotor numbering); the plan&apos;s first wrench allocated, held between samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="tilt_cmd_2" valueReference="78" description="Tilt command of rotor 2: left arm (0, +l, 0), tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins as rotor 1 (the TiltingQuadrotor&apos;s rotor numbering); the plan&apos;s first wrench allocated, held between samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="tilt_cmd_3" valueReference="79" description="Tilt command of rotor 3: front arm (+l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins against rotor 1 (the TiltingQuadrotor&apos;s rotor numbering); the plan&apos;s first wrench allocated, held between samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="tilt_cmd_4" valueReference="80" description="Tilt command of rotor 4: back arm (-l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins as rotor 3 (the TiltingQuadrotor&apos;s rotor numbering); the plan&apos;s first wrench allocated, held between samples" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="force_cmd_x" valueReference="81" description="Virtual force flown, body x (the plan&apos;s first stage; before the allocation&apos;s limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="force_cmd_y" valueReference="82" description="Virtual force flown, body y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="force_cmd_z" valueReference="83" description="Virtual force flown, body z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="torque_cmd_x" valueReference="84" description="Virtual torque flown, body x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="torque_cmd_y" valueReference="85" description="Virtual torque flown, body y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="torque_cmd_z" valueReference="86" description="Virtual torque flown, body z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="error_x" valueReference="87" description="Position error ref_x - x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="error_y" valueReference="88" description="Position error ref_y - y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="error_z" valueReference="89" description="Position error ref_z - z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="attitude_error" valueReference="90" description="|e_R|, Lee&apos;s attitude error (the sine of the angle between the attitude and its reference)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="allocation_saturated" valueReference="91" description="1 when the allocation clamped a rotor&apos;s speed to [w_min, w_max] or its tilt to [-tilt_max, tilt_max] (rotor by rotor, no redistribution), else 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="nmpc_converged" valueReference="92" description="The last solve met nmpc_tolerance within nmpc_max_iterations (false: the holocopter law&apos;s wrench is flown until the next sample, and calls return Warning)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="nmpc_iterations" valueReference="93" description="PANOC iterations of the last solve" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="nmpc_solves" valueReference="94" description="Solves so far" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="nmpc_fallbacks" valueReference="95" description="Solves so far that fell back to the holocopter law" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="nmpc_residual" valueReference="96" description="Fixed-point residual the last solve reached (scaled decision; -1 when the solve met a non-finite cost)" causality="local" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="update_time" valueReference="97" description="Time of the last solve" causality="local" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="nmpc_initial" valueReference="98" description="The last solve was the one when initialization ended: the start time&apos;s sample solves again with the inputs then" causality="local" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="nmpc_plan_1_fx" valueReference="99" description="The plan of the last solve: stage 1 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="nmpc_plan_1_fy" valueReference="100" description="The plan of the last solve: stage 1 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="nmpc_plan_1_fz" valueReference="101" description="The plan of the last solve: stage 1 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="nmpc_plan_1_tx" valueReference="102" description="The plan of the last solve: stage 1 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="nmpc_plan_1_ty" valueReference="103" description="The plan of the last solve: stage 1 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="nmpc_plan_1_tz" valueReference="104" description="The plan of the last solve: stage 1 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="nmpc_plan_2_fx" valueReference="105" description="The plan of the last solve: stage 2 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="nmpc_plan_2_fy" valueReference="106" description="The plan of the last solve: stage 2 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="nmpc_plan_2_fz" valueReference="107" description="The plan of the last solve: stage 2 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="nmpc_plan_2_tx" valueReference="108" description="The plan of the last solve: stage 2 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="nmpc_plan_2_ty" valueReference="109" description="The plan of the last solve: stage 2 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="nmpc_plan_2_tz" valueReference="110" description="The plan of the last solve: stage 2 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="nmpc_plan_3_fx" valueReference="111" description="The plan of the last solve: stage 3 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="nmpc_plan_3_fy" valueReference="112" description="The plan of the last solve: stage 3 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="nmpc_plan_3_fz" valueReference="113" description="The plan of the last solve: stage 3 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="nmpc_plan_3_tx" valueReference="114" description="The plan of the last solve: stage 3 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="nmpc_plan_3_ty" valueReference="115" description="The plan of the last solve: stage 3 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="nmpc_plan_3_tz" valueReference="116" description="The plan of the last solve: stage 3 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="nmpc_plan_4_fx" valueReference="117" description="The plan of the last solve: stage 4 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="nmpc_plan_4_fy" valueReference="118" description="The plan of the last solve: stage 4 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="nmpc_plan_4_fz" valueReference="119" description="The plan of the last solve: stage 4 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="nmpc_plan_4_tx" valueReference="120" description="The plan of the last solve: stage 4 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="nmpc_plan_4_ty" valueReference="121" description="The plan of the last solve: stage 4 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="nmpc_plan_4_tz" valueReference="122" description="The plan of the last solve: stage 4 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="nmpc_plan_5_fx" valueReference="123" description="The plan of the last solve: stage 5 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="nmpc_plan_5_fy" valueReference="124" description="The plan of the last solve: stage 5 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="nmpc_plan_5_fz" valueReference="125" description="The plan of the last solve: stage 5 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="nmpc_plan_5_tx" valueReference="126" description="The plan of the last solve: stage 5 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="nmpc_plan_5_ty" valueReference="127" description="The plan of the last solve: stage 5 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="nmpc_plan_5_tz" valueReference="128" description="The plan of the last solve: stage 5 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="nmpc_plan_6_fx" valueReference="129" description="The plan of the last solve: stage 6 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="nmpc_plan_6_fy" valueReference="130" description="The plan of the last solve: stage 6 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="nmpc_plan_6_fz" valueReference="131" description="The plan of the last solve: stage 6 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="nmpc_plan_6_tx" valueReference="132" description="The plan of the last solve: stage 6 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="nmpc_plan_6_ty" valueReference="133" description="The plan of the last solve: stage 6 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="nmpc_plan_6_tz" valueReference="134" description="The plan of the last solve: stage 6 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="nmpc_plan_7_fx" valueReference="135" description="The plan of the last solve: stage 7 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="nmpc_plan_7_fy" valueReference="136" description="The plan of the last solve: stage 7 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="nmpc_plan_7_fz" valueReference="137" description="The plan of the last solve: stage 7 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="nmpc_plan_7_tx" valueReference="138" description="The plan of the last solve: stage 7 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="nmpc_plan_7_ty" valueReference="139" description="The plan of the last solve: stage 7 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="nmpc_plan_7_tz" valueReference="140" description="The plan of the last solve: stage 7 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="nmpc_plan_8_fx" valueReference="141" description="The plan of the last solve: stage 8 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="nmpc_plan_8_fy" valueReference="142" description="The plan of the last solve: stage 8 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="nmpc_plan_8_fz" valueReference="143" description="The plan of the last solve: stage 8 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="nmpc_plan_8_tx" valueReference="144" description="The plan of the last solve: stage 8 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="nmpc_plan_8_ty" valueReference="145" description="The plan of the last solve: stage 8 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="nmpc_plan_8_tz" valueReference="146" description="The plan of the last solve: stage 8 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="nmpc_plan_9_fx" valueReference="147" description="The plan of the last solve: stage 9 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="nmpc_plan_9_fy" valueReference="148" description="The plan of the last solve: stage 9 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="nmpc_plan_9_fz" valueReference="149" description="The plan of the last solve: stage 9 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="nmpc_plan_9_tx" valueReference="150" description="The plan of the last solve: stage 9 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="nmpc_plan_9_ty" valueReference="151" description="The plan of the last solve: stage 9 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="nmpc_plan_9_tz" valueReference="152" description="The plan of the last solve: stage 9 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="nmpc_plan_10_fx" valueReference="153" description="The plan of the last solve: stage 10 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="nmpc_plan_10_fy" valueReference="154" description="The plan of the last solve: stage 10 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="nmpc_plan_10_fz" valueReference="155" description="The plan of the last solve: stage 10 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="nmpc_plan_10_tx" valueReference="156" description="The plan of the last solve: stage 10 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="nmpc_plan_10_ty" valueReference="157" description="The plan of the last solve: stage 10 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="nmpc_plan_10_tz" valueReference="158" description="The plan of the last solve: stage 10 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="nmpc_plan_11_fx" valueReference="159" description="The plan of the last solve: stage 11 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="nmpc_plan_11_fy" valueReference="160" description="The plan of the last solve: stage 11 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="nmpc_plan_11_fz" valueReference="161" description="The plan of the last solve: stage 11 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="nmpc_plan_11_tx" valueReference="162" description="The plan of the last solve: stage 11 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="nmpc_plan_11_ty" valueReference="163" description="The plan of the last solve: stage 11 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="nmpc_plan_11_tz" valueReference="164" description="The plan of the last solve: stage 11 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="nmpc_plan_12_fx" valueReference="165" description="The plan of the last solve: stage 12 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="nmpc_plan_12_fy" valueReference="166" description="The plan of the last solve: stage 12 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="nmpc_plan_12_fz" valueReference="167" description="The plan of the last solve: stage 12 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="nmpc_plan_12_tx" valueReference="168" description="The plan of the last solve: stage 12 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="nmpc_plan_12_ty" valueReference="169" description="The plan of the last solve: stage 12 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="nmpc_plan_12_tz" valueReference="170" description="The plan of the last solve: stage 12 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="nmpc_plan_13_fx" valueReference="171" description="The plan of the last solve: stage 13 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="nmpc_plan_13_fy" valueReference="172" description="The plan of the last solve: stage 13 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="nmpc_plan_13_fz" valueReference="173" description="The plan of the last solve: stage 13 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="nmpc_plan_13_tx" valueReference="174" description="The plan of the last solve: stage 13 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="nmpc_plan_13_ty" valueReference="175" description="The plan of the last solve: stage 13 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="nmpc_plan_13_tz" valueReference="176" description="The plan of the last solve: stage 13 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="nmpc_plan_14_fx" valueReference="177" description="The plan of the last solve: stage 14 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="nmpc_plan_14_fy" valueReference="178" description="The plan of the last solve: stage 14 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="nmpc_plan_14_fz" valueReference="179" description="The plan of the last solve: stage 14 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="nmpc_plan_14_tx" valueReference="180" description="The plan of the last solve: stage 14 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="nmpc_plan_14_ty" valueReference="181" description="The plan of the last solve: stage 14 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="nmpc_plan_14_tz" valueReference="182" description="The plan of the last solve: stage 14 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="nmpc_plan_15_fx" valueReference="183" description="The plan of the last solve: stage 15 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="nmpc_plan_15_fy" valueReference="184" description="The plan of the last solve: stage 15 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="nmpc_plan_15_fz" valueReference="185" description="The plan of the last solve: stage 15 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="nmpc_plan_15_tx" valueReference="186" description="The plan of the last solve: stage 15 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="nmpc_plan_15_ty" valueReference="187" description="The plan of the last solve: stage 15 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="nmpc_plan_15_tz" valueReference="188" description="The plan of the last solve: stage 15 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="nmpc_plan_16_fx" valueReference="189" description="The plan of the last solve: stage 16 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="nmpc_plan_16_fy" valueReference="190" description="The plan of the last solve: stage 16 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="nmpc_plan_16_fz" valueReference="191" description="The plan of the last solve: stage 16 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="nmpc_plan_16_tx" valueReference="192" description="The plan of the last solve: stage 16 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="nmpc_plan_16_ty" valueReference="193" description="The plan of the last solve: stage 16 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="nmpc_plan_16_tz" valueReference="194" description="The plan of the last solve: stage 16 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="nmpc_plan_17_fx" valueReference="195" description="The plan of the last solve: stage 17 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="nmpc_plan_17_fy" valueReference="196" description="The plan of the last solve: stage 17 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="nmpc_plan_17_fz" valueReference="197" description="The plan of the last solve: stage 17 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="nmpc_plan_17_tx" valueReference="198" description="The plan of the last solve: stage 17 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="nmpc_plan_17_ty" valueReference="199" description="The plan of the last solve: stage 17 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="nmpc_plan_17_tz" valueReference="200" description="The plan of the last solve: stage 17 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="nmpc_plan_18_fx" valueReference="201" description="The plan of the last solve: stage 18 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="nmpc_plan_18_fy" valueReference="202" description="The plan of the last solve: stage 18 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="nmpc_plan_18_fz" valueReference="203" description="The plan of the last solve: stage 18 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="nmpc_plan_18_tx" valueReference="204" description="The plan of the last solve: stage 18 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="nmpc_plan_18_ty" valueReference="205" description="The plan of the last solve: stage 18 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="nmpc_plan_18_tz" valueReference="206" description="The plan of the last solve: stage 18 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="nmpc_plan_19_fx" valueReference="207" description="The plan of the last solve: stage 19 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="nmpc_plan_19_fy" valueReference="208" description="The plan of the last solve: stage 19 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="nmpc_plan_19_fz" valueReference="209" description="The plan of the last solve: stage 19 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="nmpc_plan_19_tx" valueReference="210" description="The plan of the last solve: stage 19 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="nmpc_plan_19_ty" valueReference="211" description="The plan of the last solve: stage 19 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="nmpc_plan_19_tz" valueReference="212" description="The plan of the last solve: stage 19 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="nmpc_plan_20_fx" valueReference="213" description="The plan of the last solve: stage 20 of 20&apos;s virtual wrench, body fx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="nmpc_plan_20_fy" valueReference="214" description="The plan of the last solve: stage 20 of 20&apos;s virtual wrench, body fy (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="nmpc_plan_20_fz" valueReference="215" description="The plan of the last solve: stage 20 of 20&apos;s virtual wrench, body fz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="nmpc_plan_20_tx" valueReference="216" description="The plan of the last solve: stage 20 of 20&apos;s virtual wrench, body tx (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="nmpc_plan_20_ty" valueReference="217" description="The plan of the last solve: stage 20 of 20&apos;s virtual wrench, body ty (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="nmpc_plan_20_tz" valueReference="218" description="The plan of the last solve: stage 20 of 20&apos;s virtual wrench, body tz (stage 1 is flown until the next sample; the next solve starts from the plan shifted by the stages elapsed)" causality="local" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies="40 61"/>
      <Unknown index="89" dependencies="41 62"/>
      <Unknown index="90" dependencies="42 63"/>
      <Unknown index="91" dependencies="52 55 58 67 68 69 70"/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="74" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="75" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="76" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="77" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="78" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="79" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="80" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="81" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="82" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="83" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="84" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="85" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36 38 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="86" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 36 38 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="87" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 37 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="88" dependencies="40 61"/>
      <Unknown index="89" dependencies="41 62"/>
      <Unknown index="90" dependencies="42 63"/>
      <Unknown index="91" dependencies="52 55 58 67 68 69 70"/>
      <Unknown index="92" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
      <Unknown index="93" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
