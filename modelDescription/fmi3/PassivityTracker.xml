<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PassivityTracker" instantiationToken="{eb8a53b8-db61-37d0-38b8-4eb38f60ea01}" description="Tracking law: seed 001&apos;s passivity-based control (outer PD with feed-forward, an inner loop shaping the Euler-angle dynamics without cancelling them; the seed&apos;s gains) on the tracking family&apos;s interface, with seed 001&apos;s wrench estimator switchable" generationTool="quadfmu 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="PassivityTracker" needsCompletedIntegratorStep="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true"/>
  <CoSimulation modelIdentifier="PassivityTracker" canHandleVariableCommunicationStepSize="true" hasEventMode="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true"/>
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
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes, initialization and event handling"/>
    <Category name="logStatusWarning" description="Calls that return Warning"/>
    <Category name="logStatusError" description="Calls that return Error or Fatal, with the reason"/>
    <Category name="logAll" description="Every call, with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-8" stepSize="0.002"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="internal_step" valueReference="1" description="Co-Simulation: fixed step of the internal RK4 solver (ignored in Model Exchange, and by sampled models, which step at their sample period)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" max="0.1" start="0.001"/>
    <Float64 name="mass" valueReference="2" description="Vehicle mass (Quadrotor default)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.001" max="1000.0" start="1.5"/>
    <Float64 name="g" valueReference="3" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0.0" max="100.0" start="9.80665"/>
    <Float64 name="Ixx" valueReference="4" description="Inertia about body x (Quadrotor default)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-9" max="1000.0" start="0.029125"/>
    <Float64 name="Iyy" valueReference="5" description="Inertia about body y (Quadrotor default)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-9" max="1000.0" start="0.029125"/>
    <Float64 name="Izz" valueReference="6" description="Inertia about body z (Quadrotor default)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-9" max="1000.0" start="0.055225"/>
    <Float64 name="arm_length" valueReference="7" description="Arm length l of the mixer (Quadrotor default)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10.0" start="0.255"/>
    <Float64 name="k_f" valueReference="8" description="Rotor thrust coefficient (Quadrotor default)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/rad2" min="1e-12" max="1.0" start="5.84e-6"/>
    <Float64 name="k_m" valueReference="9" description="Rotor drag-torque coefficient (Quadrotor default)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s2/rad2" min="0.0" max="1.0" start="3.5039999999999996e-7"/>
    <Float64 name="w_min" valueReference="10" description="Minimum rotor speed command (Quadrotor default)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.0" max="100000.0" start="0.0"/>
    <Float64 name="w_max" valueReference="11" description="Maximum rotor speed command (Quadrotor default)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.0" max="100000.0" start="1100.0"/>
    <Float64 name="sample_period" valueReference="12" description="Co-Simulation: the law samples its inputs and steps its states (forward Euler) every sample_period; the outputs always follow the current inputs. Model Exchange: continuous" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-5" max="1.0" start="0.002"/>
    <String name="layout" valueReference="13" description="Rotor layout of the mixer: &apos;+&apos; (rotor 1 on the nose, seed 000) or &apos;x&apos; (rotor 1 front-right, 45 deg off the nose); rotors count counter-clockwise seen from above; must be the plant&apos;s" causality="parameter" variability="fixed" initial="exact">
      <Start value="+"/>
    </String>
    <Boolean name="rotor_1_clockwise" valueReference="14" description="Mixer: rotors 1 and 3 spin clockwise seen from above, 2 and 4 counter-clockwise; false: the other way round; must be the plant&apos;s" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="ref_x" valueReference="15" description="Reference position, world ENU x (east); from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="ref_y" valueReference="16" description="Reference position, world ENU y (north); from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="ref_z" valueReference="17" description="Reference position, world ENU z (up); from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m" start="1.5"/>
    <Float64 name="ref_vx" valueReference="18" description="Reference velocity, world ENU x; from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="ref_vy" valueReference="19" description="Reference velocity, world ENU y; from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="ref_vz" valueReference="20" description="Reference velocity, world ENU z; from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="ref_ax" valueReference="21" description="Reference acceleration (feed-forward), world ENU x; from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m/s2" start="0.0"/>
    <Float64 name="ref_ay" valueReference="22" description="Reference acceleration (feed-forward), world ENU y; from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m/s2" start="0.0"/>
    <Float64 name="ref_az" valueReference="23" description="Reference acceleration (feed-forward), world ENU z; from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m/s2" start="0.0"/>
    <Float64 name="ref_jx" valueReference="24" description="Reference jerk, world ENU x (optional: leave 0 when the source has none); from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m/s3" start="0.0"/>
    <Float64 name="ref_jy" valueReference="25" description="Reference jerk, world ENU y (optional: leave 0 when the source has none); from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m/s3" start="0.0"/>
    <Float64 name="ref_jz" valueReference="26" description="Reference jerk, world ENU z (optional: leave 0 when the source has none); from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="m/s3" start="0.0"/>
    <Float64 name="ref_yaw" valueReference="27" description="Reference heading: the ZYX yaw, counter-clockwise from world x (east) seen from above; from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="ref_yaw_rate" valueReference="28" description="Rate of ref_yaw; from the reference source (mission or guidance), finite" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="x" valueReference="29" description="Vehicle position, world ENU x (east) (Quadrotor.x)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="y" valueReference="30" description="Vehicle position, world ENU y (north) (Quadrotor.y)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="z" valueReference="31" description="Vehicle position, world ENU z (up) (Quadrotor.z)" causality="input" variability="continuous" unit="m" start="1.5"/>
    <Float64 name="vx" valueReference="32" description="Vehicle velocity, world ENU x (Quadrotor.vx)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vy" valueReference="33" description="Vehicle velocity, world ENU y (Quadrotor.vy)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vz" valueReference="34" description="Vehicle velocity, world ENU z (Quadrotor.vz)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="qw" valueReference="35" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component w (Quadrotor.qw)" causality="input" variability="continuous" unit="1" start="1.0"/>
    <Float64 name="qx" valueReference="36" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component x (Quadrotor.qx)" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="qy" valueReference="37" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component y (Quadrotor.qy)" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="qz" valueReference="38" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component z (Quadrotor.qz)" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="p" valueReference="39" description="Angular rate about body FLU x (forward, roll rate), in the body frame (Quadrotor.p)" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="q" valueReference="40" description="Angular rate about body FLU y (left, pitch rate), in the body frame (Quadrotor.q)" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="r" valueReference="41" description="Angular rate about body FLU z (up, yaw rate), in the body frame (Quadrotor.r)" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="rotor_speed_cmd_1" valueReference="42" description="Speed command of rotor 1 (&apos;+&apos;: front, body (+l, 0, 0); &apos;x&apos;: front-right, body (+c, -c, 0), c = l/sqrt(2); spins clockwise seen from above, the other way when rotor_1_clockwise = false; the plant&apos;s layout and spins must match this controller&apos;s)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="rotor_speed_cmd_2" valueReference="43" description="Speed command of rotor 2 (&apos;+&apos;: left, body (0, +l, 0); &apos;x&apos;: front-left, body (+c, +c, 0), c = l/sqrt(2); spins counter-clockwise seen from above, the other way when rotor_1_clockwise = false; the plant&apos;s layout and spins must match this controller&apos;s)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="rotor_speed_cmd_3" valueReference="44" description="Speed command of rotor 3 (&apos;+&apos;: back, body (-l, 0, 0); &apos;x&apos;: back-left, body (-c, +c, 0), c = l/sqrt(2); spins clockwise seen from above, the other way when rotor_1_clockwise = false; the plant&apos;s layout and spins must match this controller&apos;s)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="rotor_speed_cmd_4" valueReference="45" description="Speed command of rotor 4 (&apos;+&apos;: right, body (0, -l, 0); &apos;x&apos;: back-right, body (-c, -c, 0), c = l/sqrt(2); spins counter-clockwise seen from above, the other way when rotor_1_clockwise = false; the plant&apos;s layout and spins must match this controller&apos;s)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="thrust_cmd" valueReference="46" description="Collective thrust command" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="torque_x" valueReference="47" description="Roll torque command" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="torque_y" valueReference="48" description="Pitch torque command" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="torque_z" valueReference="49" description="Yaw torque command" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="roll_des" valueReference="50" description="Desired roll (ZYX) of the law&apos;s attitude command" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pitch_des" valueReference="51" description="Desired pitch (ZYX) of the law&apos;s attitude command" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="yaw_des" valueReference="52" description="Desired yaw (ZYX) of the law&apos;s attitude command" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="error_x" valueReference="53" description="Position error ref_x - x" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="error_y" valueReference="54" description="Position error ref_y - y" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="error_z" valueReference="55" description="Position error ref_z - z" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Boolean name="wrench_estimator" valueReference="56" description="Seed 001&apos;s momentum-based external-wrench estimator (order r = 2): on, the law cancels the estimated force and torque; off, its states hold and the estimates read 0" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="est_c0" valueReference="57" description="Pole c0 of the force estimate&apos;s G(s) = c0^r / (s + c0)^r (the seed&apos;s 10, with k0 = c0): a constant force is estimated to 5 % in 4.74 / c0 s, 0.47 s at the default; est_c0 x sample_period must not exceed 1" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="1e-6" max="100000.0" start="10.0"/>
    <Float64 name="est_c0_torque" valueReference="58" description="Pole of the torque estimate&apos;s G(s): the seed&apos;s c0 = 10 (it uses one c0 for the whole wrench), except CascadeTracker&apos;s 7, which keeps its attitude loops&apos; phase margin &gt;= 45 deg (43.0 deg at 10, 46.8 at 7; docs/margins.md); a constant torque is estimated to 5 % in 4.74 / est_c0_torque s; est_c0_torque x sample_period must not exceed 1" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="1e-6" max="100000.0" start="10.0"/>
    <Float64 name="est_momentum_x" valueReference="59" description="Wrench estimator state, x component: the integral of the estimate plus the modelled momentum rate; its start is the vehicle&apos;s initial momentum (0 at rest: a vehicle that starts moving with these at 0 shows its momentum as a transient of the estimate, decaying at est_c0)" causality="local" variability="continuous" initial="exact" unit="N.s" start="0.0"/>
    <Float64 name="est_momentum_y" valueReference="60" description="Wrench estimator state, y component: the integral of the estimate plus the modelled momentum rate; its start is the vehicle&apos;s initial momentum (0 at rest: a vehicle that starts moving with these at 0 shows its momentum as a transient of the estimate, decaying at est_c0)" causality="local" variability="continuous" initial="exact" unit="N.s" start="0.0"/>
    <Float64 name="est_momentum_z" valueReference="61" description="Wrench estimator state, z component: the integral of the estimate plus the modelled momentum rate; its start is the vehicle&apos;s initial momentum (0 at rest: a vehicle that starts moving with these at 0 shows its momentum as a transient of the estimate, decaying at est_c0)" causality="local" variability="continuous" initial="exact" unit="N.s" start="0.0"/>
    <Float64 name="est_momentum_roll" valueReference="62" description="Wrench estimator state, roll component: the integral of the estimate plus the modelled momentum rate; its start is the vehicle&apos;s initial momentum (0 at rest: a vehicle that starts moving with these at 0 shows its momentum as a transient of the estimate, decaying at est_c0)" causality="local" variability="continuous" initial="exact" unit="N.m.s" start="0.0"/>
    <Float64 name="est_momentum_pitch" valueReference="63" description="Wrench estimator state, pitch component: the integral of the estimate plus the modelled momentum rate; its start is the vehicle&apos;s initial momentum (0 at rest: a vehicle that starts moving with these at 0 shows its momentum as a transient of the estimate, decaying at est_c0)" causality="local" variability="continuous" initial="exact" unit="N.m.s" start="0.0"/>
    <Float64 name="est_momentum_yaw" valueReference="64" description="Wrench estimator state, yaw component: the integral of the estimate plus the modelled momentum rate; its start is the vehicle&apos;s initial momentum (0 at rest: a vehicle that starts moving with these at 0 shows its momentum as a transient of the estimate, decaying at est_c0)" causality="local" variability="continuous" initial="exact" unit="N.m.s" start="0.0"/>
    <Float64 name="est_gamma2_x" valueReference="65" description="Wrench estimator state, x component: a stage of the estimate (the last stage is the estimate, in the generalized coordinates)" causality="local" variability="continuous" initial="exact" unit="N" start="0.0"/>
    <Float64 name="est_gamma2_y" valueReference="66" description="Wrench estimator state, y component: a stage of the estimate (the last stage is the estimate, in the generalized coordinates)" causality="local" variability="continuous" initial="exact" unit="N" start="0.0"/>
    <Float64 name="est_gamma2_z" valueReference="67" description="Wrench estimator state, z component: a stage of the estimate (the last stage is the estimate, in the generalized coordinates)" causality="local" variability="continuous" initial="exact" unit="N" start="0.0"/>
    <Float64 name="est_gamma2_roll" valueReference="68" description="Wrench estimator state, roll component: a stage of the estimate (the last stage is the estimate, in the generalized coordinates)" causality="local" variability="continuous" initial="exact" unit="N.m" start="0.0"/>
    <Float64 name="est_gamma2_pitch" valueReference="69" description="Wrench estimator state, pitch component: a stage of the estimate (the last stage is the estimate, in the generalized coordinates)" causality="local" variability="continuous" initial="exact" unit="N.m" start="0.0"/>
    <Float64 name="est_gamma2_yaw" valueReference="70" description="Wrench estimator state, yaw component: a stage of the estimate (the last stage is the estimate, in the generalized coordinates)" causality="local" variability="continuous" initial="exact" unit="N.m" start="0.0"/>
    <Float64 name="der(est_momentum_x)" valueReference="71" description="Time derivative of est_momentum_x" causality="local" variability="continuous" initial="calculated" unit="N" derivative="59"/>
    <Float64 name="der(est_momentum_y)" valueReference="72" description="Time derivative of est_momentum_y" causality="local" variability="continuous" initial="calculated" unit="N" derivative="60"/>
    <Float64 name="der(est_momentum_z)" valueReference="73" description="Time derivative of est_momentum_z" causality="local" variability="continuous" initial="calculated" unit="N" derivative="61"/>
    <Float64 name="der(est_momentum_roll)" valueReference="74" description="Time derivative of est_momentum_roll" causality="local" variability="continuous" initial="calculated" unit="N.m" derivative="62"/>
    <Float64 name="der(est_momentum_pitch)" valueReference="75" description="Time derivative of est_momentum_pitch" causality="local" variability="continuous" initial="calculated" unit="N.m" derivative="63"/>
    <Float64 name="der(est_momentum_yaw)" valueReference="76" description="Time derivative of est_momentum_yaw" causality="local" variability="continuous" initial="calculated" unit="N.m" derivative="64"/>
    <Float64 name="der(est_gamma2_x)" valueReference="77" description="Time derivative of est_gamma2_x" causality="local" variability="continuous" initial="calculated" unit="N/s" derivative="65"/>
    <Float64 name="der(est_gamma2_y)" valueReference="78" description="Time derivative of est_gamma2_y" causality="local" variability="continuous" initial="calculated" unit="N/s" derivative="66"/>
    <Float64 name="der(est_gamma2_z)" valueReference="79" description="Time derivative of est_gamma2_z" causality="local" variability="continuous" initial="calculated" unit="N/s" derivative="67"/>
    <Float64 name="der(est_gamma2_roll)" valueReference="80" description="Time derivative of est_gamma2_roll" causality="local" variability="continuous" initial="calculated" unit="N.m/s" derivative="68"/>
    <Float64 name="der(est_gamma2_pitch)" valueReference="81" description="Time derivative of est_gamma2_pitch" causality="local" variability="continuous" initial="calculated" unit="N.m/s" derivative="69"/>
    <Float64 name="der(est_gamma2_yaw)" valueReference="82" description="Time derivative of est_gamma2_yaw" causality="local" variability="continuous" initial="calculated" unit="N.m/s" derivative="70"/>
    <Float64 name="est_force_x" valueReference="83" description="Estimated external force, world x (0 with wrench_estimator off)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="est_force_y" valueReference="84" description="Estimated external force, world y (0 with wrench_estimator off)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="est_force_z" valueReference="85" description="Estimated external force, world z (0 with wrench_estimator off)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="est_torque_x" valueReference="86" description="Estimated external torque, body x (0 with wrench_estimator off)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="est_torque_y" valueReference="87" description="Estimated external torque, body y (0 with wrench_estimator off)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="est_torque_z" valueReference="88" description="Estimated external torque, body z (0 with wrench_estimator off)" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Boolean name="eso" valueReference="89" description="Seed 002&apos;s extended state observer of the lumped attitude disturbance: on, the law cancels the torque J D_hat (with wrench_estimator on too, the estimator gives the force and the observer the torque); off, its states hold" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="eso_beta1" valueReference="90" description="Extended state observer gain beta_1 (seed 002: 10): with eso_beta2 the error poles are the roots of s^2 + beta_1 s + beta_2; forward Euler at sample_period must keep them inside the unit circle" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="1e-6" max="100000.0" start="10.0"/>
    <Float64 name="eso_beta2" valueReference="91" description="Extended state observer gain beta_2 (seed 002: 100): the disturbance estimate&apos;s bandwidth is sqrt(beta_2) rad/s" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="1e-6" max="10000000000.0" start="100.0"/>
    <Float64 name="eso_rate_x" valueReference="92" description="Extended state observer state: the body x rate estimate omega_hat (seed 002&apos;s Omega_hat; held with eso off)" causality="local" variability="continuous" initial="exact" unit="rad/s" start="0.0"/>
    <Float64 name="eso_rate_y" valueReference="93" description="Extended state observer state: the body y rate estimate omega_hat (seed 002&apos;s Omega_hat; held with eso off)" causality="local" variability="continuous" initial="exact" unit="rad/s" start="0.0"/>
    <Float64 name="eso_rate_z" valueReference="94" description="Extended state observer state: the body z rate estimate omega_hat (seed 002&apos;s Omega_hat; held with eso off)" causality="local" variability="continuous" initial="exact" unit="rad/s" start="0.0"/>
    <Float64 name="eso_disturbance_x" valueReference="95" description="Extended state observer state: the lumped angular-acceleration disturbance estimate D_hat about body x (seed 002; held with eso off; the law cancels the torque J D_hat with eso on)" causality="output" variability="continuous" initial="exact" unit="rad/s2" start="0.0"/>
    <Float64 name="eso_disturbance_y" valueReference="96" description="Extended state observer state: the lumped angular-acceleration disturbance estimate D_hat about body y (seed 002; held with eso off; the law cancels the torque J D_hat with eso on)" causality="output" variability="continuous" initial="exact" unit="rad/s2" start="0.0"/>
    <Float64 name="eso_disturbance_z" valueReference="97" description="Extended state observer state: the lumped angular-acceleration disturbance estimate D_hat about body z (seed 002; held with eso off; the law cancels the torque J D_hat with eso on)" causality="output" variability="continuous" initial="exact" unit="rad/s2" start="0.0"/>
    <Float64 name="der(eso_rate_x)" valueReference="98" description="Time derivative of eso_rate_x" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="92"/>
    <Float64 name="der(eso_rate_y)" valueReference="99" description="Time derivative of eso_rate_y" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="93"/>
    <Float64 name="der(eso_rate_z)" valueReference="100" description="Time derivative of eso_rate_z" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="94"/>
    <Float64 name="der(eso_disturbance_x)" valueReference="101" description="Time derivative of eso_disturbance_x" causality="local" variability="continuous" initial="calculated" unit="rad/s3" derivative="95"/>
    <Float64 name="der(eso_disturbance_y)" valueReference="102" description="Time derivative of eso_disturbance_y" causality="local" variability="continuous" initial="calculated" unit="rad/s3" derivative="96"/>
    <Float64 name="der(eso_disturbance_z)" valueReference="103" description="Time derivative of eso_disturbance_z" causality="local" variability="continuous" initial="calculated" unit="rad/s3" derivative="97"/>
    <Float64 name="pbc_kp" valueReference="104" description="Position gain K_p (the seed&apos;s 1.5 I)" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="0.0" max="10000.0" start="1.5"/>
    <Float64 name="pbc_kd" valueReference="105" description="Velocity gain K_D (0.82 damping with pbc_kp). The seed&apos;s I (0.41 damping) leaves 41.9 deg of phase margin in the position loops with the wrench estimator on (docs/margins.md)" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="10000.0" start="2.0"/>
    <Float64 name="pbc_sigma" valueReference="106" description="Coupling sigma of eta_dot_r and v_eta (the seed&apos;s 25); K_0 = sigma D_0" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="10000.0" start="25.0"/>
    <Float64 name="pbc_nu" valueReference="107" description="Coupling nu of eta_ddot_r: the angular loop&apos;s damping is nu + D_0 and its stiffness 2 sigma D_0. The seed&apos;s 10 with its D_0 is a 25 rad/s, 0.45-damped roll loop with 24 deg of phase margin at the plant input; 20 with pbc_D0_xy = 2.5 is 11 rad/s, 1.0-damped (&gt;= 48 deg, docs/margins.md)" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="10000.0" start="20.0"/>
    <Float64 name="pbc_D0_xy" valueReference="108" description="Roll/pitch damping D_0 / J (K_0 / J = 62.5 1/s2 with pbc_sigma). The seed&apos;s 15 N.m.s/rad on its 1.2416 kg.m2 (12.1 1/s) gives 24 deg of phase margin at the plant input (docs/margins.md)" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="100000.0" start="2.5"/>
    <Float64 name="pbc_D0_z" valueReference="109" description="Yaw damping D_0 / J (a 5 rad/s, 2-damped yaw loop with pbc_nu and pbc_sigma). The seed&apos;s 15 N.m.s/rad on its 2.4832 kg.m2 (6.04 1/s) gives 32 deg of phase margin in yaw (docs/margins.md)" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="100000.0" start="0.5"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="42" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 65 66 67 68 69 70 95 96 97"/>
    <Output valueReference="43" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 65 66 67 68 69 70 95 96 97"/>
    <Output valueReference="44" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 65 66 67 68 69 70 95 96 97"/>
    <Output valueReference="45" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 65 66 67 68 69 70 95 96 97"/>
    <Output valueReference="46" dependencies="15 16 17 18 19 20 21 22 23 29 30 31 32 33 34 65 66 67"/>
    <Output valueReference="47" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 65 66 67 68 95"/>
    <Output valueReference="48" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 65 66 67 68 69 70 96"/>
    <Output valueReference="49" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 65 66 67 68 69 70 97"/>
    <Output valueReference="50" dependencies="15 16 17 18 19 20 21 22 23 27 29 30 31 32 33 34 65 66 67"/>
    <Output valueReference="51" dependencies="15 16 17 18 19 20 21 22 23 27 29 30 31 32 33 34 65 66 67"/>
    <Output valueReference="52" dependencies="27"/>
    <Output valueReference="53" dependencies="15 29"/>
    <Output valueReference="54" dependencies="16 30"/>
    <Output valueReference="55" dependencies="17 31"/>
    <Output valueReference="83" dependencies="65"/>
    <Output valueReference="84" dependencies="66"/>
    <Output valueReference="85" dependencies="67"/>
    <Output valueReference="86" dependencies="68"/>
    <Output valueReference="87" dependencies="35 36 37 38 68 69 70"/>
    <Output valueReference="88" dependencies="35 36 37 38 68 69 70"/>
    <Output valueReference="95" dependencies="95"/>
    <Output valueReference="96" dependencies="96"/>
    <Output valueReference="97" dependencies="97"/>
    <ContinuousStateDerivative valueReference="71" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 65 66 67 68 69 70 95 96 97"/>
    <ContinuousStateDerivative valueReference="72" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 65 66 67 68 69 70 95 96 97"/>
    <ContinuousStateDerivative valueReference="73" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 65 66 67 68 69 70 95 96 97"/>
    <ContinuousStateDerivative valueReference="74" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 65 66 67 68 69 70 95 96 97"/>
    <ContinuousStateDerivative valueReference="75" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 65 66 67 68 69 70 95 96 97"/>
    <ContinuousStateDerivative valueReference="76" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 65 66 67 68 69 70 95 96 97"/>
    <ContinuousStateDerivative valueReference="77" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 59 65 66 67 68 69 70 95 96 97"/>
    <ContinuousStateDerivative valueReference="78" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 60 65 66 67 68 69 70 95 96 97"/>
    <ContinuousStateDerivative valueReference="79" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 61 65 66 67 68 69 70 95 96 97"/>
    <ContinuousStateDerivative valueReference="80" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 62 65 66 67 68 69 70 95 96 97"/>
    <ContinuousStateDerivative valueReference="81" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 63 65 66 67 68 69 70 95 96 97"/>
    <ContinuousStateDerivative valueReference="82" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 64 65 66 67 68 69 70 95 96 97"/>
    <ContinuousStateDerivative valueReference="98" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 65 66 67 68 69 70 92 95 96 97"/>
    <ContinuousStateDerivative valueReference="99" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 65 66 67 68 69 70 93 95 96 97"/>
    <ContinuousStateDerivative valueReference="100" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 65 66 67 68 69 70 94 95 96 97"/>
    <ContinuousStateDerivative valueReference="101" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 65 66 67 68 69 70 92 95 96 97"/>
    <ContinuousStateDerivative valueReference="102" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 65 66 67 68 69 70 93 95 96 97"/>
    <ContinuousStateDerivative valueReference="103" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 65 66 67 68 69 70 94 95 96 97"/>
    <InitialUnknown valueReference="42" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 65 66 67 68 69 70 89 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="43" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 65 66 67 68 69 70 89 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="44" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 65 66 67 68 69 70 89 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="45" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 65 66 67 68 69 70 89 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="46" dependencies="2 3 13 15 16 17 18 19 20 21 22 23 29 30 31 32 33 34 56 65 66 67 104 105"/>
    <InitialUnknown valueReference="47" dependencies="2 3 4 5 6 13 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 65 66 67 68 89 95 104 105 106 107 108"/>
    <InitialUnknown valueReference="48" dependencies="2 3 4 5 6 13 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 65 66 67 68 69 70 89 96 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="49" dependencies="2 3 4 5 6 13 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 65 66 67 68 69 70 89 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="50" dependencies="2 3 13 15 16 17 18 19 20 21 22 23 27 29 30 31 32 33 34 56 65 66 67 104 105"/>
    <InitialUnknown valueReference="51" dependencies="2 3 13 15 16 17 18 19 20 21 22 23 27 29 30 31 32 33 34 56 65 66 67 104 105"/>
    <InitialUnknown valueReference="52" dependencies="13 27"/>
    <InitialUnknown valueReference="53" dependencies="13 15 29"/>
    <InitialUnknown valueReference="54" dependencies="13 16 30"/>
    <InitialUnknown valueReference="55" dependencies="13 17 31"/>
    <InitialUnknown valueReference="71" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 65 66 67 68 69 70 89 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="72" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 65 66 67 68 69 70 89 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="73" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 65 66 67 68 69 70 89 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="74" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 65 66 67 68 69 70 89 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="75" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 65 66 67 68 69 70 89 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="76" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 65 66 67 68 69 70 89 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="77" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 57 59 65 66 67 68 69 70 89 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="78" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 57 60 65 66 67 68 69 70 89 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="79" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 57 61 65 66 67 68 69 70 89 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="80" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 58 62 65 66 67 68 69 70 89 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="81" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 58 63 65 66 67 68 69 70 89 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="82" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 58 64 65 66 67 68 69 70 89 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="83" dependencies="13 56 65"/>
    <InitialUnknown valueReference="84" dependencies="13 56 66"/>
    <InitialUnknown valueReference="85" dependencies="13 56 67"/>
    <InitialUnknown valueReference="86" dependencies="13 56 68"/>
    <InitialUnknown valueReference="87" dependencies="13 35 36 37 38 56 68 69 70"/>
    <InitialUnknown valueReference="88" dependencies="13 35 36 37 38 56 68 69 70"/>
    <InitialUnknown valueReference="98" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 65 66 67 68 69 70 89 90 92 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="99" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 65 66 67 68 69 70 89 90 93 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="100" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 65 66 67 68 69 70 89 90 94 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="101" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 65 66 67 68 69 70 89 91 92 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="102" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 65 66 67 68 69 70 89 91 93 95 96 97 104 105 106 107 108 109"/>
    <InitialUnknown valueReference="103" dependencies="2 3 4 5 6 7 8 9 10 11 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 56 65 66 67 68 69 70 89 91 94 95 96 97 104 105 106 107 108 109"/>
  </ModelStructure>
</fmiModelDescription>
