<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CascadeTracker" guid="{ddfc9e45-a733-85e2-e3c9-109346c30661}" description="Tracking law: seed 000&apos;s cascade (heading-frame position PD, altitude PID with anti-windup, attitude and yaw PDs, priority mixer) on the tracking family&apos;s interface, with seed 001&apos;s wrench estimator switchable" generationTool="quadfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="CascadeTracker" completedIntegratorStepNotNeeded="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="CascadeTracker" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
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
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N.s">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="N/s">
      <BaseUnit kg="1" m="1" s="-3"/>
    </Unit>
    <Unit name="N.m/s">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s3">
      <BaseUnit s="-3" rad="1"/>
      <DisplayUnit name="deg/s3" factor="57.29577951308232"/>
    </Unit>
    <Unit name="1/s3">
      <BaseUnit s="-3"/>
    </Unit>
    <Unit name="m.s">
      <BaseUnit m="1" s="1"/>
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
    <ScalarVariable name="mass" valueReference="2" description="Vehicle mass (Quadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="g" valueReference="3" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" max="100.0" start="9.80665"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="Ixx" valueReference="4" description="Inertia about body x (Quadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000.0" start="0.029125"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="Iyy" valueReference="5" description="Inertia about body y (Quadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000.0" start="0.029125"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="Izz" valueReference="6" description="Inertia about body z (Quadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000.0" start="0.055225"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="arm_length" valueReference="7" description="Arm length l of the mixer (Quadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10.0" start="0.255"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="k_f" valueReference="8" description="Rotor thrust coefficient (Quadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/rad2" min="1e-12" max="1.0" start="5.84e-6"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="k_m" valueReference="9" description="Rotor drag-torque coefficient (Quadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2/rad2" min="0.0" max="1.0" start="3.5039999999999996e-7"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="w_min" valueReference="10" description="Minimum rotor speed command (Quadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="w_max" valueReference="11" description="Maximum rotor speed command (Quadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" max="100000.0" start="1100.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="sample_period" valueReference="12" description="Co-Simulation: the law samples its inputs and steps its states (forward Euler) every sample_period; the outputs always follow the current inputs. Model Exchange: continuous" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-5" max="1.0" start="0.002"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="layout" valueReference="13" description="Rotor layout of the mixer: &apos;+&apos; (rotor 1 on the nose, seed 000) or &apos;x&apos; (rotor 1 front-right, 45 deg off the nose); rotors count counter-clockwise seen from above; must be the plant&apos;s" causality="parameter" variability="fixed" initial="exact">
      <String start="+"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="rotor_1_clockwise" valueReference="14" description="Mixer: rotors 1 and 3 spin clockwise seen from above, 2 and 4 counter-clockwise; false: the other way round; must be the plant&apos;s" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="ref_x" valueReference="15" description="Reference position, world ENU x (east); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="ref_y" valueReference="16" description="Reference position, world ENU y (north); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="ref_z" valueReference="17" description="Reference position, world ENU z (up); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="ref_vx" valueReference="18" description="Reference velocity, world ENU x; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="ref_vy" valueReference="19" description="Reference velocity, world ENU y; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="ref_vz" valueReference="20" description="Reference velocity, world ENU z; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="ref_ax" valueReference="21" description="Reference acceleration (feed-forward), world ENU x; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="ref_ay" valueReference="22" description="Reference acceleration (feed-forward), world ENU y; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="ref_az" valueReference="23" description="Reference acceleration (feed-forward), world ENU z; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="ref_jx" valueReference="24" description="Reference jerk, world ENU x (optional: leave 0 when the source has none); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="ref_jy" valueReference="25" description="Reference jerk, world ENU y (optional: leave 0 when the source has none); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="ref_jz" valueReference="26" description="Reference jerk, world ENU z (optional: leave 0 when the source has none); from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="ref_yaw" valueReference="27" description="Reference heading: the ZYX yaw, counter-clockwise from world x (east) seen from above; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="ref_yaw_rate" valueReference="28" description="Rate of ref_yaw; from the reference source (mission or guidance), finite" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="x" valueReference="29" description="Vehicle position, world ENU x (east) (Quadrotor.x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="y" valueReference="30" description="Vehicle position, world ENU y (north) (Quadrotor.y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="z" valueReference="31" description="Vehicle position, world ENU z (up) (Quadrotor.z)" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="vx" valueReference="32" description="Vehicle velocity, world ENU x (Quadrotor.vx)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="vy" valueReference="33" description="Vehicle velocity, world ENU y (Quadrotor.vy)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="vz" valueReference="34" description="Vehicle velocity, world ENU z (Quadrotor.vz)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="qw" valueReference="35" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component w (Quadrotor.qw)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="qx" valueReference="36" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component x (Quadrotor.qx)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="qy" valueReference="37" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component y (Quadrotor.qy)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="qz" valueReference="38" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component z (Quadrotor.qz)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="p" valueReference="39" description="Angular rate about body FLU x (forward, roll rate), in the body frame (Quadrotor.p)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="q" valueReference="40" description="Angular rate about body FLU y (left, pitch rate), in the body frame (Quadrotor.q)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="r" valueReference="41" description="Angular rate about body FLU z (up, yaw rate), in the body frame (Quadrotor.r)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="rotor_speed_cmd_1" valueReference="42" description="Speed command of rotor 1 (&apos;+&apos;: front, body (+l, 0, 0); &apos;x&apos;: front-right, body (+c, -c, 0), c = l/sqrt(2); spins clockwise seen from above, the other way when rotor_1_clockwise = false; the plant&apos;s layout and spins must match this controller&apos;s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="rotor_speed_cmd_2" valueReference="43" description="Speed command of rotor 2 (&apos;+&apos;: left, body (0, +l, 0); &apos;x&apos;: front-left, body (+c, +c, 0), c = l/sqrt(2); spins counter-clockwise seen from above, the other way when rotor_1_clockwise = false; the plant&apos;s layout and spins must match this controller&apos;s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="rotor_speed_cmd_3" valueReference="44" description="Speed command of rotor 3 (&apos;+&apos;: back, body (-l, 0, 0); &apos;x&apos;: back-left, body (-c, +c, 0), c = l/sqrt(2); spins clockwise seen from above, the other way when rotor_1_clockwise = false; the plant&apos;s layout and spins must match this controller&apos;s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="rotor_speed_cmd_4" valueReference="45" description="Speed command of rotor 4 (&apos;+&apos;: right, body (0, -l, 0); &apos;x&apos;: back-right, body (-c, -c, 0), c = l/sqrt(2); spins counter-clockwise seen from above, the other way when rotor_1_clockwise = false; the plant&apos;s layout and spins must match this controller&apos;s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="thrust_cmd" valueReference="46" description="Collective thrust command" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="torque_x" valueReference="47" description="Roll torque command" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="torque_y" valueReference="48" description="Pitch torque command" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="torque_z" valueReference="49" description="Yaw torque command" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="roll_des" valueReference="50" description="Desired roll (ZYX) of the law&apos;s attitude command" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="pitch_des" valueReference="51" description="Desired pitch (ZYX) of the law&apos;s attitude command" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="yaw_des" valueReference="52" description="Desired yaw (ZYX) of the law&apos;s attitude command" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="error_x" valueReference="53" description="Position error ref_x - x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="error_y" valueReference="54" description="Position error ref_y - y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="error_z" valueReference="55" description="Position error ref_z - z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="wrench_estimator" valueReference="56" description="Seed 001&apos;s momentum-based external-wrench estimator (order r = 2): on, the law cancels the estimated force and torque; off, its states hold and the estimates read 0" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="est_c0" valueReference="57" description="Pole c0 of the force estimate&apos;s G(s) = c0^r / (s + c0)^r (the seed&apos;s 10, with k0 = c0): a constant force is estimated to 5 % in 4.74 / c0 s, 0.47 s at the default; est_c0 x sample_period must not exceed 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-6" max="100000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="est_c0_torque" valueReference="58" description="Pole of the torque estimate&apos;s G(s): the seed&apos;s c0 = 10 (it uses one c0 for the whole wrench), except CascadeTracker&apos;s 7, which keeps its attitude loops&apos; phase margin &gt;= 45 deg (43.0 deg at 10, 46.8 at 7; docs/margins.md); a constant torque is estimated to 5 % in 4.74 / est_c0_torque s; est_c0_torque x sample_period must not exceed 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-6" max="100000.0" start="7.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="est_momentum_x" valueReference="59" description="Wrench estimator state, x component: the integral of the estimate plus the modelled momentum rate; its start is the vehicle&apos;s initial momentum (0 at rest: a vehicle that starts moving with these at 0 shows its momentum as a transient of the estimate, decaying at est_c0)" causality="local" variability="continuous" initial="exact">
      <Real unit="N.s" start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="est_momentum_y" valueReference="60" description="Wrench estimator state, y component: the integral of the estimate plus the modelled momentum rate; its start is the vehicle&apos;s initial momentum (0 at rest: a vehicle that starts moving with these at 0 shows its momentum as a transient of the estimate, decaying at est_c0)" causality="local" variability="continuous" initial="exact">
      <Real unit="N.s" start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="est_momentum_z" valueReference="61" description="Wrench estimator state, z component: the integral of the estimate plus the modelled momentum rate; its start is the vehicle&apos;s initial momentum (0 at rest: a vehicle that starts moving with these at 0 shows its momentum as a transient of the estimate, decaying at est_c0)" causality="local" variability="continuous" initial="exact">
      <Real unit="N.s" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="est_momentum_roll" valueReference="62" description="Wrench estimator state, roll component: the integral of the estimate plus the modelled momentum rate; its start is the vehicle&apos;s initial momentum (0 at rest: a vehicle that starts moving with these at 0 shows its momentum as a transient of the estimate, decaying at est_c0)" causality="local" variability="continuous" initial="exact">
      <Real unit="N.m.s" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="est_momentum_pitch" valueReference="63" description="Wrench estimator state, pitch component: the integral of the estimate plus the modelled momentum rate; its start is the vehicle&apos;s initial momentum (0 at rest: a vehicle that starts moving with these at 0 shows its momentum as a transient of the estimate, decaying at est_c0)" causality="local" variability="continuous" initial="exact">
      <Real unit="N.m.s" start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="est_momentum_yaw" valueReference="64" description="Wrench estimator state, yaw component: the integral of the estimate plus the modelled momentum rate; its start is the vehicle&apos;s initial momentum (0 at rest: a vehicle that starts moving with these at 0 shows its momentum as a transient of the estimate, decaying at est_c0)" causality="local" variability="continuous" initial="exact">
      <Real unit="N.m.s" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="est_gamma2_x" valueReference="65" description="Wrench estimator state, x component: a stage of the estimate (the last stage is the estimate, in the generalized coordinates)" causality="local" variability="continuous" initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="est_gamma2_y" valueReference="66" description="Wrench estimator state, y component: a stage of the estimate (the last stage is the estimate, in the generalized coordinates)" causality="local" variability="continuous" initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="est_gamma2_z" valueReference="67" description="Wrench estimator state, z component: a stage of the estimate (the last stage is the estimate, in the generalized coordinates)" causality="local" variability="continuous" initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="est_gamma2_roll" valueReference="68" description="Wrench estimator state, roll component: a stage of the estimate (the last stage is the estimate, in the generalized coordinates)" causality="local" variability="continuous" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="est_gamma2_pitch" valueReference="69" description="Wrench estimator state, pitch component: a stage of the estimate (the last stage is the estimate, in the generalized coordinates)" causality="local" variability="continuous" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="est_gamma2_yaw" valueReference="70" description="Wrench estimator state, yaw component: a stage of the estimate (the last stage is the estimate, in the generalized coordinates)" causality="local" variability="continuous" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="der(est_momentum_x)" valueReference="71" description="Time derivative of est_momentum_x" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="60"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="der(est_momentum_y)" valueReference="72" description="Time derivative of est_momentum_y" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="61"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="der(est_momentum_z)" valueReference="73" description="Time derivative of est_momentum_z" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="62"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="der(est_momentum_roll)" valueReference="74" description="Time derivative of est_momentum_roll" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="63"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="der(est_momentum_pitch)" valueReference="75" description="Time derivative of est_momentum_pitch" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="64"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="der(est_momentum_yaw)" valueReference="76" description="Time derivative of est_momentum_yaw" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="65"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="der(est_gamma2_x)" valueReference="77" description="Time derivative of est_gamma2_x" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="66"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="der(est_gamma2_y)" valueReference="78" description="Time derivative of est_gamma2_y" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="67"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="der(est_gamma2_z)" valueReference="79" description="Time derivative of est_gamma2_z" causality="local" variability="continuous" initial="calculated">
      <Real unit="N/s" derivative="68"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="der(est_gamma2_roll)" valueReference="80" description="Time derivative of est_gamma2_roll" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="69"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="der(est_gamma2_pitch)" valueReference="81" description="Time derivative of est_gamma2_pitch" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="70"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="der(est_gamma2_yaw)" valueReference="82" description="Time derivative of est_gamma2_yaw" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m/s" derivative="71"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="est_force_x" valueReference="83" description="Estimated external force, world x (0 with wrench_estimator off)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="est_force_y" valueReference="84" description="Estimated external force, world y (0 with wrench_estimator off)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="est_force_z" valueReference="85" description="Estimated external force, world z (0 with wrench_estimator off)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="est_torque_x" valueReference="86" description="Estimated external torque, body x (0 with wrench_estimator off)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="est_torque_y" valueReference="87" description="Estimated external torque, body y (0 with wrench_estimator off)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="est_torque_z" valueReference="88" description="Estimated external torque, body z (0 with wrench_estimator off)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="eso" valueReference="89" description="Seed 002&apos;s extended state observer of the lumped attitude disturbance: on, the law cancels the torque J D_hat (with wrench_estimator on too, the estimator gives the force and the observer the torque); off, its states hold" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="eso_beta1" valueReference="90" description="Extended state observer gain beta_1 (seed 002: 10): with eso_beta2 the error poles are the roots of s^2 + beta_1 s + beta_2; forward Euler at sample_period must keep them inside the unit circle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-6" max="100000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="eso_beta2" valueReference="91" description="Extended state observer gain beta_2 (seed 002: 100): the disturbance estimate&apos;s bandwidth is sqrt(beta_2) rad/s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="10000000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="eso_rate_x" valueReference="92" description="Extended state observer state: the body x rate estimate omega_hat (seed 002&apos;s Omega_hat; held with eso off)" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="eso_rate_y" valueReference="93" description="Extended state observer state: the body y rate estimate omega_hat (seed 002&apos;s Omega_hat; held with eso off)" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="eso_rate_z" valueReference="94" description="Extended state observer state: the body z rate estimate omega_hat (seed 002&apos;s Omega_hat; held with eso off)" causality="local" variability="continuous" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="eso_disturbance_x" valueReference="95" description="Extended state observer state: the lumped angular-acceleration disturbance estimate D_hat about body x (seed 002; held with eso off; the law cancels the torque J D_hat with eso on)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="eso_disturbance_y" valueReference="96" description="Extended state observer state: the lumped angular-acceleration disturbance estimate D_hat about body y (seed 002; held with eso off; the law cancels the torque J D_hat with eso on)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="eso_disturbance_z" valueReference="97" description="Extended state observer state: the lumped angular-acceleration disturbance estimate D_hat about body z (seed 002; held with eso off; the law cancels the torque J D_hat with eso on)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="der(eso_rate_x)" valueReference="98" description="Time derivative of eso_rate_x" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="93"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="der(eso_rate_y)" valueReference="99" description="Time derivative of eso_rate_y" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="94"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="der(eso_rate_z)" valueReference="100" description="Time derivative of eso_rate_z" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="95"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="der(eso_disturbance_x)" valueReference="101" description="Time derivative of eso_disturbance_x" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s3" derivative="96"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="der(eso_disturbance_y)" valueReference="102" description="Time derivative of eso_disturbance_y" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s3" derivative="97"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="der(eso_disturbance_z)" valueReference="103" description="Time derivative of eso_disturbance_z" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s3" derivative="98"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="kp_z" valueReference="104" description="Altitude P gain [m/s^2 per m]: with kd_z a 3 rad/s, 0.9-damped vertical loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" max="10000.0" start="9.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="ki_z" valueReference="105" description="Altitude I gain [m/s^2 per m s]: removes the hover thrust error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s3" min="0.0" max="10000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="kd_z" valueReference="106" description="Altitude D gain [m/s^2 per m/s] on the vertical velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="10000.0" start="5.4"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="integral_limit" valueReference="107" description="Anti-windup: bound of the altitude integral" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m.s" min="0.0" max="10000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="kp_xy" valueReference="108" description="Horizontal P gain: a 1.5 rad/s outer loop, well below the attitude loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" max="10000.0" start="2.25"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="kd_xy" valueReference="109" description="Horizontal D gain on the velocity error (0.9 damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="10000.0" start="2.7"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="max_tilt" valueReference="110" description="Tilt limit of the desired roll and pitch (20 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="1.2" start="0.35"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="error_max" valueReference="111" description="Bound of the horizontal position error before the avoidance force is added (lets the field outweigh a distant setpoint)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="kp_att" valueReference="112" description="Roll/pitch P gain [rad/s^2 per rad]: a 12 rad/s inner loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" max="1000000.0" start="150.0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="kd_att" valueReference="113" description="Roll/pitch D gain on the body rate (0.8 damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="100000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="kp_yaw" valueReference="114" description="Yaw P gain on the wrapped heading error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" max="1000000.0" start="9.0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="kd_yaw" valueReference="115" description="Yaw D gain on the yaw rate error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="100000.0" start="6.0"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="yaw_accel_max" valueReference="116" description="Bound of the yaw acceleration the heading PD asks for [rad/s^2]: 4 rad/s^2 is 0.22 N.m on the Iris, a quarter of its yaw authority at hover, so a sharp turn of the heading does not run rotors at their limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" max="1000000.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="altitude_integral" valueReference="117" description="State: integral of the altitude error" causality="local" variability="continuous" initial="exact">
      <Real unit="m.s" start="0.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="der(altitude_integral)" valueReference="118" description="Altitude error (anti-windup applied)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" derivative="118"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="43" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 66 67 68 69 70 71 96 97 98 118"/>
      <Unknown index="44" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 66 67 68 69 70 71 96 97 98 118"/>
      <Unknown index="45" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 66 67 68 69 70 71 96 97 98 118"/>
      <Unknown index="46" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 66 67 68 69 70 71 96 97 98 118"/>
      <Unknown index="47" dependencies="18 32 35 36 37 38 39 68 118"/>
      <Unknown index="48" dependencies="16 17 19 20 22 23 30 31 33 34 36 37 38 39 40 66 67 68 69 96"/>
      <Unknown index="49" dependencies="16 17 19 20 22 23 30 31 33 34 36 37 38 39 41 66 67 68 69 70 71 97"/>
      <Unknown index="50" dependencies="28 29 36 37 38 39 42 69 70 71 98"/>
      <Unknown index="51" dependencies="16 17 19 20 22 23 30 31 33 34 36 37 38 39 66 67 68"/>
      <Unknown index="52" dependencies="16 17 19 20 22 23 30 31 33 34 36 37 38 39 66 67 68"/>
      <Unknown index="53" dependencies="28"/>
      <Unknown index="54" dependencies="16 30"/>
      <Unknown index="55" dependencies="17 31"/>
      <Unknown index="56" dependencies="18 32"/>
      <Unknown index="84" dependencies="66"/>
      <Unknown index="85" dependencies="67"/>
      <Unknown index="86" dependencies="68"/>
      <Unknown index="87" dependencies="69"/>
      <Unknown index="88" dependencies="36 37 38 39 69 70 71"/>
      <Unknown index="89" dependencies="36 37 38 39 69 70 71"/>
      <Unknown index="96" dependencies="96"/>
      <Unknown index="97" dependencies="97"/>
      <Unknown index="98" dependencies="98"/>
    </Outputs>
    <Derivatives>
      <Unknown index="72" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 66 67 68 69 70 71 96 97 98 118"/>
      <Unknown index="73" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 66 67 68 69 70 71 96 97 98 118"/>
      <Unknown index="74" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 66 67 68 69 70 71 96 97 98 118"/>
      <Unknown index="75" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 66 67 68 69 70 71 96 97 98 118"/>
      <Unknown index="76" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 66 67 68 69 70 71 96 97 98 118"/>
      <Unknown index="77" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 66 67 68 69 70 71 96 97 98 118"/>
      <Unknown index="78" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 60 66 67 68 69 70 71 96 97 98 118"/>
      <Unknown index="79" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 61 66 67 68 69 70 71 96 97 98 118"/>
      <Unknown index="80" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 62 66 67 68 69 70 71 96 97 98 118"/>
      <Unknown index="81" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 63 66 67 68 69 70 71 96 97 98 118"/>
      <Unknown index="82" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 64 66 67 68 69 70 71 96 97 98 118"/>
      <Unknown index="83" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 65 66 67 68 69 70 71 96 97 98 118"/>
      <Unknown index="99" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 66 67 68 69 70 71 93 96 97 98 118"/>
      <Unknown index="100" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 66 67 68 69 70 71 94 96 97 98 118"/>
      <Unknown index="101" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 66 67 68 69 70 71 95 96 97 98 118"/>
      <Unknown index="102" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 66 67 68 69 70 71 93 96 97 98 118"/>
      <Unknown index="103" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 66 67 68 69 70 71 94 96 97 98 118"/>
      <Unknown index="104" dependencies="16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 66 67 68 69 70 71 95 96 97 98 118"/>
      <Unknown index="119" dependencies="18 32 35 36 37 38 39 68 118"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="43" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 66 67 68 69 70 71 90 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="44" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 66 67 68 69 70 71 90 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="45" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 66 67 68 69 70 71 90 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="46" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 66 67 68 69 70 71 90 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="47" dependencies="3 4 9 11 12 14 18 32 35 36 37 38 39 57 68 105 106 107 118"/>
      <Unknown index="48" dependencies="3 4 5 14 16 17 19 20 22 23 30 31 33 34 36 37 38 39 40 57 66 67 68 69 90 96 109 110 111 112 113 114"/>
      <Unknown index="49" dependencies="3 4 6 14 16 17 19 20 22 23 30 31 33 34 36 37 38 39 41 57 66 67 68 69 70 71 90 97 109 110 111 112 113 114"/>
      <Unknown index="50" dependencies="7 14 28 29 36 37 38 39 42 57 69 70 71 90 98 115 116 117"/>
      <Unknown index="51" dependencies="3 4 14 16 17 19 20 22 23 30 31 33 34 36 37 38 39 57 66 67 68 109 110 111 112"/>
      <Unknown index="52" dependencies="3 4 14 16 17 19 20 22 23 30 31 33 34 36 37 38 39 57 66 67 68 109 110 111 112"/>
      <Unknown index="53" dependencies="14 28"/>
      <Unknown index="54" dependencies="14 16 30"/>
      <Unknown index="55" dependencies="14 17 31"/>
      <Unknown index="56" dependencies="14 18 32"/>
      <Unknown index="72" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 66 67 68 69 70 71 90 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="73" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 66 67 68 69 70 71 90 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="74" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 66 67 68 69 70 71 90 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="75" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 66 67 68 69 70 71 90 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="76" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 66 67 68 69 70 71 90 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="77" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 66 67 68 69 70 71 90 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="78" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 58 60 66 67 68 69 70 71 90 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="79" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 58 61 66 67 68 69 70 71 90 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="80" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 58 62 66 67 68 69 70 71 90 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="81" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 59 63 66 67 68 69 70 71 90 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="82" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 59 64 66 67 68 69 70 71 90 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="83" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 59 65 66 67 68 69 70 71 90 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="84" dependencies="14 57 66"/>
      <Unknown index="85" dependencies="14 57 67"/>
      <Unknown index="86" dependencies="14 57 68"/>
      <Unknown index="87" dependencies="14 57 69"/>
      <Unknown index="88" dependencies="14 36 37 38 39 57 69 70 71"/>
      <Unknown index="89" dependencies="14 36 37 38 39 57 69 70 71"/>
      <Unknown index="99" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 66 67 68 69 70 71 90 91 93 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="100" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 66 67 68 69 70 71 90 91 94 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="101" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 66 67 68 69 70 71 90 91 95 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="102" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 66 67 68 69 70 71 90 92 93 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="103" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 66 67 68 69 70 71 90 92 94 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="104" dependencies="3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 19 20 22 23 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 57 66 67 68 69 70 71 90 92 95 96 97 98 105 106 107 109 110 111 112 113 114 115 116 117 118"/>
      <Unknown index="119" dependencies="3 4 9 11 12 14 18 32 35 36 37 38 39 57 68 105 106 107 108 118"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
