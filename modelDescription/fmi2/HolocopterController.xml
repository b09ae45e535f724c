<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HolocopterController" guid="{73d3567b-fc9a-4e43-89ee-a9e8393bd310}" description="Seed 003&apos;s holocopter control for the TiltingQuadrotor: a virtual wrench from the position and full-attitude errors (Lee&apos;s SO(3) law), the seed&apos;s pseudo-inverse allocation to rotor speeds and tilts, clamped and flagged" generationTool="quadfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="HolocopterController" completedIntegratorStepNotNeeded="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="HolocopterController" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="1">
      <BaseUnit/>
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
    <ScalarVariable name="sample_period" valueReference="14" description="Co-Simulation: the law samples its inputs every sample_period; the outputs always follow the current inputs. Model Exchange: continuous" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-5" max="1.0" start="0.002"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="holo_kp_xy" valueReference="15" description="Horizontal position gain K_p / m (a 3 rad/s loop: translation needs no tilt of the body here)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" max="10000.0" start="9.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="holo_kp_z" valueReference="16" description="Vertical position gain K_p / m" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" max="10000.0" start="9.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="holo_kv_xy" valueReference="17" description="Horizontal velocity gain K_v / m (0.9 damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="10000.0" start="5.4"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="holo_kv_z" valueReference="18" description="Vertical velocity gain K_v / m (0.9 damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="10000.0" start="5.4"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="holo_kR_xy" valueReference="19" description="Roll/pitch attitude gain K_R / J (a 12 rad/s loop)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" max="1000000.0" start="144.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="holo_kR_z" valueReference="20" description="Yaw attitude gain K_R / J (6 rad/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" max="1000000.0" start="36.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="holo_kOmega_xy" valueReference="21" description="Roll/pitch rate gain K_Omega / J (0.9 damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="100000.0" start="21.6"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="holo_kOmega_z" valueReference="22" description="Yaw rate gain K_Omega / J (0.9 damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="100000.0" start="10.8"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="ref_x" valueReference="23" description="Reference position, world ENU x (east); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="ref_y" valueReference="24" description="Reference position, world ENU y (north); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="ref_z" valueReference="25" description="Reference position, world ENU z (up); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="ref_vx" valueReference="26" description="Reference velocity, world ENU x; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="ref_vy" valueReference="27" description="Reference velocity, world ENU y; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="ref_vz" valueReference="28" description="Reference velocity, world ENU z; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="ref_ax" valueReference="29" description="Reference acceleration (feed-forward), world ENU x; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="ref_ay" valueReference="30" description="Reference acceleration (feed-forward), world ENU y; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="ref_az" valueReference="31" description="Reference acceleration (feed-forward), world ENU z; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="ref_jx" valueReference="32" description="Reference jerk, world ENU x (optional: leave 0 when the source has none); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="ref_jy" valueReference="33" description="Reference jerk, world ENU y (optional: leave 0 when the source has none); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="ref_jz" valueReference="34" description="Reference jerk, world ENU z (optional: leave 0 when the source has none); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="ref_yaw" valueReference="35" description="Reference heading: the ZYX yaw, counter-clockwise from world x (east) seen from above; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="ref_yaw_rate" valueReference="36" description="Rate of ref_yaw; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="ref_yaw_acc" valueReference="37" description="Second derivative of ref_yaw; from MissionTrajectory.ref_yaw_acc (0 when the source has none)" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="ref_roll" valueReference="38" description="Reference roll (ZYX, world ENU to body FLU); from MissionTrajectory.ref_roll" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="ref_roll_rate" valueReference="39" description="Rate of ref_roll" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="ref_roll_acc" valueReference="40" description="Second derivative of ref_roll" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="ref_pitch" valueReference="41" description="Reference pitch (ZYX, world ENU to body FLU); from MissionTrajectory.ref_pitch" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="ref_pitch_rate" valueReference="42" description="Rate of ref_pitch" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="ref_pitch_acc" valueReference="43" description="Second derivative of ref_pitch" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="x" valueReference="44" description="Vehicle position, world ENU x (east) (TiltingQuadrotor.x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="y" valueReference="45" description="Vehicle position, world ENU y (north) (TiltingQuadrotor.y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="z" valueReference="46" description="Vehicle position, world ENU z (up) (TiltingQuadrotor.z)" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="vx" valueReference="47" description="Vehicle velocity, world ENU x (TiltingQuadrotor.vx)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="vy" valueReference="48" description="Vehicle velocity, world ENU y (TiltingQuadrotor.vy)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="vz" valueReference="49" description="Vehicle velocity, world ENU z (TiltingQuadrotor.vz)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="qw" valueReference="50" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component w (TiltingQuadrotor.qw)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="qx" valueReference="51" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component x (TiltingQuadrotor.qx)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="qy" valueReference="52" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component y (TiltingQuadrotor.qy)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="qz" valueReference="53" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component z (TiltingQuadrotor.qz)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="p" valueReference="54" description="Angular rate about body FLU x (forward, roll rate), in the body frame (TiltingQuadrotor.p)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="q" valueReference="55" description="Angular rate about body FLU y (left, pitch rate), in the body frame (TiltingQuadrotor.q)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="r" valueReference="56" description="Angular rate about body FLU z (up, yaw rate), in the body frame (TiltingQuadrotor.r)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="rotor_speed_cmd_1" valueReference="57" description="Speed command of rotor 1: right arm (0, -l, 0) body FLU, tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins clockwise seen from above unless rotor_1_clockwise is false (the TiltingQuadrotor&apos;s rotor numbering)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="rotor_speed_cmd_2" valueReference="58" description="Speed command of rotor 2: left arm (0, +l, 0), tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins as rotor 1 (the TiltingQuadrotor&apos;s rotor numbering)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="rotor_speed_cmd_3" valueReference="59" description="Speed command of rotor 3: front arm (+l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins against rotor 1 (the TiltingQuadrotor&apos;s rotor numbering)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="rotor_speed_cmd_4" valueReference="60" description="Speed command of rotor 4: back arm (-l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins as rotor 3 (the TiltingQuadrotor&apos;s rotor numbering)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="tilt_cmd_1" valueReference="61" description="Tilt command of rotor 1: right arm (0, -l, 0) body FLU, tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins clockwise seen from above unless rotor_1_clockwise is false (the TiltingQuadrotor&apos;s rotor numbering)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="tilt_cmd_2" valueReference="62" description="Tilt command of rotor 2: left arm (0, +l, 0), tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins as rotor 1 (the TiltingQuadrotor&apos;s rotor numbering)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="tilt_cmd_3" valueReference="63" description="Tilt command of rotor 3: front arm (+l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins against rotor 1 (the TiltingQuadrotor&apos;s rotor numbering)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="tilt_cmd_4" valueReference="64" description="Tilt command of rotor 4: back arm (-l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins as rotor 3 (the TiltingQuadrotor&apos;s rotor numbering)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="force_cmd_x" valueReference="65" description="Virtual force, body x (before the allocation&apos;s limits)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="force_cmd_y" valueReference="66" description="Virtual force, body y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="force_cmd_z" valueReference="67" description="Virtual force, body z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="torque_cmd_x" valueReference="68" description="Virtual torque, body x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="torque_cmd_y" valueReference="69" description="Virtual torque, body y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="torque_cmd_z" valueReference="70" description="Virtual torque, body z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="error_x" valueReference="71" description="Position error ref_x - x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="error_y" valueReference="72" description="Position error ref_y - y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="error_z" valueReference="73" description="Position error ref_z - z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="attitude_error" valueReference="74" description="|e_R|, Lee&apos;s attitude error (the sine of the angle between the attitude and its reference)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="allocation_saturated" valueReference="75" description="1 when the allocation clamped a rotor&apos;s speed to [w_min, w_max] or its tilt to [-tilt_max, tilt_max] (rotor by rotor, no redistribution), else 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="58" dependencies="24 25 26 27 28 29 30 31 32 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="59" dependencies="24 25 26 27 28 29 30 31 32 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="60" dependencies="24 25 26 27 28 29 30 31 32 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="61" dependencies="24 25 26 27 28 29 30 31 32 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="62" dependencies="24 25 26 27 28 29 30 31 32 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="63" dependencies="24 25 26 27 28 29 30 31 32 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="64" dependencies="24 25 26 27 28 29 30 31 32 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="65" dependencies="24 25 26 27 28 29 30 31 32 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="66" dependencies="24 25 26 27 28 29 30 31 32 45 46 47 48 49 50 51 52 53 54"/>
      <Unknown index="67" dependencies="24 25 26 27 28 29 30 31 32 45 46 47 48 49 50 51 52 53 54"/>
      <Unknown index="68" dependencies="24 25 26 27 28 29 30 31 32 45 46 47 48 49 50 51 52 53 54"/>
      <Unknown index="69" dependencies="36 37 38 39 40 41 42 43 44 51 52 53 54 55 56 57"/>
      <Unknown index="70" dependencies="36 37 38 39 40 41 42 43 44 51 52 53 54 55 56 57"/>
      <Unknown index="71" dependencies="36 37 38 39 40 41 42 43 44 51 52 53 54 55 56 57"/>
      <Unknown index="72" dependencies="24 45"/>
      <Unknown index="73" dependencies="25 46"/>
      <Unknown index="74" dependencies="26 47"/>
      <Unknown index="75" dependencies="36 39 42 51 52 53 54"/>
      <Unknown index="76" dependencies="24 25 26 27 28 29 30 31 32 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="58" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="59" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="60" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="61" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="62" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="63" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="64" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="65" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
      <Unknown index="66" dependencies="3 4 16 17 18 19 24 25 26 27 28 29 30 31 32 45 46 47 48 49 50 51 52 53 54"/>
      <Unknown index="67" dependencies="3 4 16 17 18 19 24 25 26 27 28 29 30 31 32 45 46 47 48 49 50 51 52 53 54"/>
      <Unknown index="68" dependencies="3 4 16 17 18 19 24 25 26 27 28 29 30 31 32 45 46 47 48 49 50 51 52 53 54"/>
      <Unknown index="69" dependencies="5 6 7 20 22 36 37 38 39 40 41 42 43 44 51 52 53 54 55 56 57"/>
      <Unknown index="70" dependencies="5 6 7 20 22 36 37 38 39 40 41 42 43 44 51 52 53 54 55 56 57"/>
      <Unknown index="71" dependencies="5 6 7 21 23 36 37 38 39 40 41 42 43 44 51 52 53 54 55 56 57"/>
      <Unknown index="72" dependencies="24 45"/>
      <Unknown index="73" dependencies="25 46"/>
      <Unknown index="74" dependencies="26 47"/>
      <Unknown index="75" dependencies="36 39 42 51 52 53 54"/>
      <Unknown index="76" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
