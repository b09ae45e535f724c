<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="FollowController" instantiationToken="{327e8dd8-475d-1632-7fce-34956a186341}" description="Safe person following: setpoint on the person&apos;s trail, a safety filter (exponential CBF on remembered range points) on the commanded acceleration, a blocked state; seed 000&apos;s cascade (altitude PID, position PD, attitude PD, yaw PD, priority mixer); an avoidance method ahead of the filter (seed 000&apos;s repulsive + vortex field, seed 004&apos;s fuzzy law on DepthSections&apos; image sections, or seed 001&apos;s APF repulsion on the rays&apos; points) and seed 000&apos;s rigid setpoint selectable" generationTool="quadfmu 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="FollowController" needsCompletedIntegratorStep="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true"/>
  <CoSimulation modelIdentifier="FollowController" canHandleVariableCommunicationStepSize="true" hasEventMode="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="1/s3">
      <BaseUnit s="-3"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m.s">
      <BaseUnit m="1" s="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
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
    <Unit name="m4/s">
      <BaseUnit m="4" s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes, initialization and event handling"/>
    <Category name="logStatusWarning" description="Calls that return Warning"/>
    <Category name="logStatusError" description="Calls that return Error or Fatal, with the reason"/>
    <Category name="logAll" description="Every call, with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-6" stepSize="0.002"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="internal_step" valueReference="1" description="Co-Simulation: fixed step of the internal RK4 solver (ignored in Model Exchange, and by sampled models, which step at their sample period)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" max="0.1" start="0.001"/>
    <Float64 name="follow_dist" valueReference="2" description="Follow distance behind the person (seed 000: 1.2 m)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="100.0" start="1.2"/>
    <Float64 name="lateral_offset" valueReference="3" description="Lateral offset of the setpoint, to the person&apos;s left" causality="parameter" variability="fixed" initial="exact" unit="m" min="-100.0" max="100.0" start="0.0"/>
    <Float64 name="altitude" valueReference="4" description="Desired altitude above the person&apos;s ground (seed 000: 1.5 m)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="100.0" start="1.5"/>
    <Float64 name="kp_z" valueReference="5" description="Altitude P gain [m/s^2 per m]: with kd_z a 3 rad/s, 0.9-damped vertical loop" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="0.0" max="10000.0" start="9.0"/>
    <Float64 name="ki_z" valueReference="6" description="Altitude I gain [m/s^2 per m s]: removes the hover thrust error" causality="parameter" variability="fixed" initial="exact" unit="1/s3" min="0.0" max="10000.0" start="2.0"/>
    <Float64 name="kd_z" valueReference="7" description="Altitude D gain [m/s^2 per m/s] on the vertical velocity" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="10000.0" start="5.4"/>
    <Float64 name="integral_limit" valueReference="8" description="Anti-windup: bound of the altitude integral" causality="parameter" variability="fixed" initial="exact" unit="m.s" min="0.0" max="10000.0" start="2.0"/>
    <Float64 name="kp_xy" valueReference="9" description="Horizontal P gain: a 1.5 rad/s outer loop, well below the attitude loop" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="0.0" max="10000.0" start="2.25"/>
    <Float64 name="kd_xy" valueReference="10" description="Horizontal D gain on the velocity error (0.9 damping)" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="10000.0" start="2.7"/>
    <Float64 name="max_tilt" valueReference="11" description="Tilt limit of the desired roll and pitch (20 deg)" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" max="1.2" start="0.35"/>
    <Float64 name="error_max" valueReference="12" description="Bound of the horizontal position error before the avoidance force is added (lets the field outweigh a distant setpoint)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="1000.0" start="2.0"/>
    <Float64 name="kp_att" valueReference="13" description="Roll/pitch P gain [rad/s^2 per rad]: a 12 rad/s inner loop" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="0.0" max="1000000.0" start="150.0"/>
    <Float64 name="kd_att" valueReference="14" description="Roll/pitch D gain on the body rate (0.8 damping)" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="100000.0" start="20.0"/>
    <Float64 name="kp_yaw" valueReference="15" description="Yaw P gain on the wrapped heading error" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="0.0" max="1000000.0" start="9.0"/>
    <Float64 name="kd_yaw" valueReference="16" description="Yaw D gain on the yaw rate error" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="100000.0" start="6.0"/>
    <Float64 name="yaw_accel_max" valueReference="17" description="Bound of the yaw acceleration the heading PD asks for [rad/s^2]: 4 rad/s^2 is 0.22 N.m on the Iris, a quarter of its yaw authority at hover, so a sharp turn of the heading does not run rotors at their limit" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="0.0" max="1000000.0" start="4.0"/>
    <Float64 name="k_rep" valueReference="18" description="Repulsive gain k_rep: reference shift at full strength (seed 000: 0.7 in CoppeliaSim units)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1000.0" start="3.0"/>
    <Float64 name="k_vor" valueReference="19" description="Vortex gain k_vor: tangential reference shift at full strength (seed 000: 0.7)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1000.0" start="1.5"/>
    <Float64 name="d_influence" valueReference="20" description="Influence radius d0 of the field, from the vehicle center" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="1000.0" start="2.5"/>
    <Float64 name="d_full" valueReference="21" description="Distance at which sigma(d) reaches 1 (full strength)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1000.0" start="0.8"/>
    <Float64 name="d_on" valueReference="22" description="Avoidance turns on when d_min falls below d_on (seed 000: 0.3 in its units)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1000.0" start="1.5"/>
    <Float64 name="d_off" valueReference="23" description="Avoidance turns off when d_min exceeds d_off; must exceed d_on (seed 000: 1.0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1000.0" start="2.2"/>
    <Float64 name="d_soft" valueReference="24" description="Blending buffer d_soft" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1000.0" start="0.2"/>
    <Float64 name="smoothing_factor" valueReference="25" description="Force smoothing a in F_k = (1 - a) F_k-1 + a F_raw at the sample period (time constant period / a = 0.1 s; the seed&apos;s 0.4 at its 50 ms step is 0.125 s)" causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-6" max="1.0" start="0.02"/>
    <Float64 name="sample_period" valueReference="26" description="Controller sample period. Co-Simulation: the discrete update (memory, trail, blocked, hysteresis) and one Euler step of the continuous states happen at the instants k * sample_period only, whatever the communication step; between samples the states hold, and every output is recomputed from the current inputs and the held states when it is read (read outputs after doStep, after setting the inputs). Model Exchange: a time event at every k * sample_period" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-5" max="1.0" start="0.002"/>
    <Float64 name="f_max" valueReference="27" description="Saturation F_max of the avoidance reference shift" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1000.0" start="2.5"/>
    <Float64 name="mass" valueReference="28" description="Vehicle mass (Quadrotor default)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.001" max="1000.0" start="1.5"/>
    <Float64 name="g" valueReference="29" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0.0" max="100.0" start="9.80665"/>
    <Float64 name="Ixx" valueReference="30" description="Inertia about body x (Quadrotor default)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-9" max="1000.0" start="0.029125"/>
    <Float64 name="Iyy" valueReference="31" description="Inertia about body y (Quadrotor default)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-9" max="1000.0" start="0.029125"/>
    <Float64 name="Izz" valueReference="32" description="Inertia about body z (Quadrotor default)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-9" max="1000.0" start="0.055225"/>
    <Float64 name="arm_length" valueReference="33" description="Arm length l of the mixer (Quadrotor default)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10.0" start="0.255"/>
    <Float64 name="k_f" valueReference="34" description="Rotor thrust coefficient (Quadrotor default)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/rad2" min="1e-12" max="1.0" start="5.84e-6"/>
    <Float64 name="k_m" valueReference="35" description="Rotor drag-torque coefficient (Quadrotor default)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s2/rad2" min="0.0" max="1.0" start="3.5039999999999996e-7"/>
    <Float64 name="w_min" valueReference="36" description="Minimum rotor speed command (Quadrotor default)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.0" max="100000.0" start="0.0"/>
    <Float64 name="w_max" valueReference="37" description="Maximum rotor speed command (Quadrotor default)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.0" max="100000.0" start="1100.0"/>
    <Boolean name="safety_filter" valueReference="38" description="Safety filter on the commanded horizontal acceleration: keeps every remembered obstacle point (the memory takes every detected one at each sample) beyond body_radius + safety_margin (exponential CBF, exact projection)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <String name="setpoint_mode" valueReference="39" description="Setpoint: trail (follow_dist of path length behind the person along the trail they walked) or behind (seed 000&apos;s rigid point behind the person along the heading)" causality="parameter" variability="fixed" initial="exact">
      <Start value="trail"/>
    </String>
    <Float64 name="body_radius" valueReference="40" description="Radius of the drone&apos;s body for the safety filter (Quadrotor: arm 0.255 m + a 10-inch rotor&apos;s 0.127 m, less the overlap)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="10.0" start="0.35"/>
    <Float64 name="safety_margin" valueReference="41" description="Margin added to body_radius by the safety filter; gaps narrower than 2 (body_radius + safety_margin) block the drone" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="10.0" start="0.05"/>
    <Float64 name="cbf_rate" valueReference="42" description="Safety filter: double pole lambda of the barrier dynamics h&apos;&apos; + 2 lambda h&apos; + lambda^2 h &gt;= 0 (approach speed towards a point at most about lambda h)" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.01" max="100.0" start="4.0"/>
    <Float64 name="cbf_delay" valueReference="43" description="Safety filter: the conditions hold at the state predicted this far ahead with the present tilt&apos;s acceleration (the attitude loop&apos;s and motors&apos; delay)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1.0" start="0.1"/>
    <Float64 name="memory_merge" valueReference="44" description="Obstacle memory: a hit closer than this to a remembered point refreshes that point (and is not kept)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10.0" start="0.05"/>
    <Float64 name="memory_age" valueReference="45" description="Obstacle memory: a point not detected again for this long is forgotten" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1000000.0" start="30.0"/>
    <Float64 name="trail_spacing" valueReference="46" description="Trail: spacing of the person&apos;s breadcrumbs (raised to (follow_dist + 2 m) / 127 when smaller, so the 128-crumb trail covers the follow distance)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="10.0" start="0.1"/>
    <Float64 name="stall_time" valueReference="47" description="Blocked: how long the safety filter must hold the drone without progress (slower than 0.2 m/s, setpoint farther than 0.3 m, correction above 0.5 m/s2)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="100.0" start="0.3"/>
    <Float64 name="yaw_scan" valueReference="48" description="Amplitude of a yaw scan added to the person&apos;s heading, yaw_scan sin(2 pi t / yaw_scan_period): pi/8 (half the 45 deg ray spacing) sweeps every bearing, so thin obstacles between rays are detected and remembered early" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="0.0" max="1.6" start="0.39269908169872414"/>
    <Float64 name="yaw_scan_period" valueReference="49" description="Period of the yaw scan" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.01" max="1000.0" start="2.5"/>
    <Boolean name="avoidance_enabled" valueReference="50" description="Apply the avoidance chosen by avoidance (off by default: with the safety filter the trail already goes round obstacles; vortex on with safety_filter off and setpoint_mode behind is seed 000&apos;s method)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <String name="avoidance" valueReference="51" description="Avoidance method when avoidance_enabled: vortex (seed 000&apos;s repulsive + vortex reference shift), fuzzy-sections (seed 004&apos;s fuzzy roll / pitch / thrust corrections from DepthSections&apos; six image sections: wire min_depth_*, occupied_*, camera_azimuth) or apf (seed 001&apos;s Khatib repulsion from the rays&apos; detected points, a velocity command); every method acts ahead of the safety filter" causality="parameter" variability="fixed" initial="exact">
      <Start value="vortex"/>
    </String>
    <Float64 name="fuzzy_k_phi_max" valueReference="52" description="avoidance = fuzzy-sections: the roll correction k_phi at the top of seed 004&apos;s Fig. 3b surface (the seed gives no number: 0.3 rad, 2.9 m/s2 sideways)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="0.0" max="1.0" start="0.3"/>
    <Float64 name="fuzzy_thrust_fraction" valueReference="53" description="avoidance = fuzzy-sections: the climb k_T as a fraction of the hover thrust (seed 004 eq. 20: 30 % of u1_des)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" max="1.0" start="0.3"/>
    <Float64 name="fuzzy_climb_rate" valueReference="54" description="avoidance = fuzzy-sections: while the manoeuvre climbs, the altitude reference rises at this rate (state climb), so the altitude loop holds the climb instead of pulling it back; the seed climbs &apos;until free space appears&apos; and gives no rate" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0.0" max="10.0" start="0.5"/>
    <Float64 name="fuzzy_climb_release" valueReference="55" description="avoidance = fuzzy-sections: once nothing asks for a climb, the climb returns to 0 with this time constant (the camera no longer sees an obstacle it is passing over; the seed is silent)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.01" max="1000.0" start="2.0"/>
    <Float64 name="fuzzy_climb_max" valueReference="56" description="avoidance = fuzzy-sections: the largest climb above the follow altitude" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="100.0" start="2.0"/>
    <Float64 name="apf_k_rep" valueReference="57" description="avoidance = apf: Khatib&apos;s gain K_rep of K_rep (1/rho - 1/rho0) / rho^2 per detected point, read as a velocity command (seed 001&apos;s city: 0.5)" causality="parameter" variability="fixed" initial="exact" unit="m4/s" min="0.0" max="1000.0" start="0.5"/>
    <Float64 name="apf_rho0" valueReference="58" description="avoidance = apf: influence distance rho0 from the vehicle centre (seed 001&apos;s city: 2 m)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.01" max="100.0" start="2.0"/>
    <Boolean name="blending" valueReference="59" description="Heuristic: blend the field in with the cubic weight w(d_min)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="hysteresis" valueReference="60" description="Heuristic: switch avoidance on below d_on and off above d_off (off: on whenever d_min &lt; d_on)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="smoothing" valueReference="61" description="Heuristic: low-pass the field (exponential smoothing)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="saturation" valueReference="62" description="Heuristic: bound the field by f_max" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="x" valueReference="63" description="Vehicle position, world ENU x (east) (Quadrotor.x)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="y" valueReference="64" description="Vehicle position, world ENU y (north) (Quadrotor.y)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="z" valueReference="65" description="Vehicle position, world ENU z (up) (Quadrotor.z)" causality="input" variability="continuous" unit="m" start="1.5"/>
    <Float64 name="vx" valueReference="66" description="Vehicle velocity, world ENU x (Quadrotor.vx)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vy" valueReference="67" description="Vehicle velocity, world ENU y (Quadrotor.vy)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vz" valueReference="68" description="Vehicle velocity, world ENU z (Quadrotor.vz)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="qw" valueReference="69" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component w (Quadrotor.qw)" causality="input" variability="continuous" unit="1" start="1.0"/>
    <Float64 name="qx" valueReference="70" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component x (Quadrotor.qx)" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="qy" valueReference="71" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component y (Quadrotor.qy)" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="qz" valueReference="72" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component z (Quadrotor.qz)" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="p" valueReference="73" description="Angular rate about body FLU x (forward, roll rate), in the body frame (Quadrotor.p)" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="q" valueReference="74" description="Angular rate about body FLU y (left, pitch rate), in the body frame (Quadrotor.q)" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="r" valueReference="75" description="Angular rate about body FLU z (up, yaw rate), in the body frame (Quadrotor.r)" causality="input" variability="continuous" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="person_x" valueReference="76" description="Person position, world ENU x (PersonTarget.x)" causality="input" variability="continuous" unit="m" start="1.2"/>
    <Float64 name="person_y" valueReference="77" description="Person position, world ENU y (PersonTarget.y)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="person_z" valueReference="78" description="Person ground level (PersonTarget.z)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="person_vx" valueReference="79" description="Person velocity, world ENU x (PersonTarget.vx)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="person_vy" valueReference="80" description="Person velocity, world ENU y (PersonTarget.vy)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="person_yaw" valueReference="81" description="Person heading, counter-clockwise from world +x (east), unwrapped (PersonTarget.yaw)" causality="input" variability="continuous" unit="rad" start="0.0"/>
    <Float64 name="person_yaw_rate" valueReference="82" description="Person heading rate (PersonTarget.yaw_rate)" causality="input" variability="continuous" unit="rad/s" start="0.0"/>
    <Boolean name="hit_N" valueReference="83" description="Ray N has a return (ProximitySensors.hit_N); false = no return, and hit_N_x/y/z are then ignored" causality="input" variability="discrete" start="false"/>
    <Boolean name="hit_NE" valueReference="84" description="Ray NE has a return (ProximitySensors.hit_NE); false = no return, and hit_NE_x/y/z are then ignored" causality="input" variability="discrete" start="false"/>
    <Boolean name="hit_E" valueReference="85" description="Ray E has a return (ProximitySensors.hit_E); false = no return, and hit_E_x/y/z are then ignored" causality="input" variability="discrete" start="false"/>
    <Boolean name="hit_SE" valueReference="86" description="Ray SE has a return (ProximitySensors.hit_SE); false = no return, and hit_SE_x/y/z are then ignored" causality="input" variability="discrete" start="false"/>
    <Boolean name="hit_S" valueReference="87" description="Ray S has a return (ProximitySensors.hit_S); false = no return, and hit_S_x/y/z are then ignored" causality="input" variability="discrete" start="false"/>
    <Boolean name="hit_SW" valueReference="88" description="Ray SW has a return (ProximitySensors.hit_SW); false = no return, and hit_SW_x/y/z are then ignored" causality="input" variability="discrete" start="false"/>
    <Boolean name="hit_W" valueReference="89" description="Ray W has a return (ProximitySensors.hit_W); false = no return, and hit_W_x/y/z are then ignored" causality="input" variability="discrete" start="false"/>
    <Boolean name="hit_NW" valueReference="90" description="Ray NW has a return (ProximitySensors.hit_NW); false = no return, and hit_NW_x/y/z are then ignored" causality="input" variability="discrete" start="false"/>
    <Float64 name="hit_N_x" valueReference="91" description="Detected point of ray N, world ENU x; read only while hit_N is true (ProximitySensors.hit_N_x)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_N_y" valueReference="92" description="Detected point of ray N, world ENU y; read only while hit_N is true (ProximitySensors.hit_N_y)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_N_z" valueReference="93" description="Detected point of ray N, world ENU z; read only while hit_N is true (ProximitySensors.hit_N_z)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_NE_x" valueReference="94" description="Detected point of ray NE, world ENU x; read only while hit_NE is true (ProximitySensors.hit_NE_x)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_NE_y" valueReference="95" description="Detected point of ray NE, world ENU y; read only while hit_NE is true (ProximitySensors.hit_NE_y)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_NE_z" valueReference="96" description="Detected point of ray NE, world ENU z; read only while hit_NE is true (ProximitySensors.hit_NE_z)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_E_x" valueReference="97" description="Detected point of ray E, world ENU x; read only while hit_E is true (ProximitySensors.hit_E_x)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_E_y" valueReference="98" description="Detected point of ray E, world ENU y; read only while hit_E is true (ProximitySensors.hit_E_y)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_E_z" valueReference="99" description="Detected point of ray E, world ENU z; read only while hit_E is true (ProximitySensors.hit_E_z)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_SE_x" valueReference="100" description="Detected point of ray SE, world ENU x; read only while hit_SE is true (ProximitySensors.hit_SE_x)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_SE_y" valueReference="101" description="Detected point of ray SE, world ENU y; read only while hit_SE is true (ProximitySensors.hit_SE_y)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_SE_z" valueReference="102" description="Detected point of ray SE, world ENU z; read only while hit_SE is true (ProximitySensors.hit_SE_z)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_S_x" valueReference="103" description="Detected point of ray S, world ENU x; read only while hit_S is true (ProximitySensors.hit_S_x)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_S_y" valueReference="104" description="Detected point of ray S, world ENU y; read only while hit_S is true (ProximitySensors.hit_S_y)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_S_z" valueReference="105" description="Detected point of ray S, world ENU z; read only while hit_S is true (ProximitySensors.hit_S_z)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_SW_x" valueReference="106" description="Detected point of ray SW, world ENU x; read only while hit_SW is true (ProximitySensors.hit_SW_x)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_SW_y" valueReference="107" description="Detected point of ray SW, world ENU y; read only while hit_SW is true (ProximitySensors.hit_SW_y)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_SW_z" valueReference="108" description="Detected point of ray SW, world ENU z; read only while hit_SW is true (ProximitySensors.hit_SW_z)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_W_x" valueReference="109" description="Detected point of ray W, world ENU x; read only while hit_W is true (ProximitySensors.hit_W_x)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_W_y" valueReference="110" description="Detected point of ray W, world ENU y; read only while hit_W is true (ProximitySensors.hit_W_y)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_W_z" valueReference="111" description="Detected point of ray W, world ENU z; read only while hit_W is true (ProximitySensors.hit_W_z)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_NW_x" valueReference="112" description="Detected point of ray NW, world ENU x; read only while hit_NW is true (ProximitySensors.hit_NW_x)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_NW_y" valueReference="113" description="Detected point of ray NW, world ENU y; read only while hit_NW is true (ProximitySensors.hit_NW_y)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="hit_NW_z" valueReference="114" description="Detected point of ray NW, world ENU z; read only while hit_NW is true (ProximitySensors.hit_NW_z)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="min_depth_I" valueReference="115" description="avoidance = fuzzy-sections: DepthSections.min_depth_I, the least depth in section I; no return reads DepthSections&apos; range_max (default 8 m). Updated as DepthSections updates it (every evaluation, or held for its update_period)" causality="input" variability="continuous" unit="m" start="8.0"/>
    <Float64 name="min_depth_II" valueReference="116" description="avoidance = fuzzy-sections: DepthSections.min_depth_II, the least depth in section II; no return reads DepthSections&apos; range_max (default 8 m). Updated as DepthSections updates it (every evaluation, or held for its update_period)" causality="input" variability="continuous" unit="m" start="8.0"/>
    <Float64 name="min_depth_III" valueReference="117" description="avoidance = fuzzy-sections: DepthSections.min_depth_III, the least depth in section III; no return reads DepthSections&apos; range_max (default 8 m). Updated as DepthSections updates it (every evaluation, or held for its update_period)" causality="input" variability="continuous" unit="m" start="8.0"/>
    <Float64 name="min_depth_IV" valueReference="118" description="avoidance = fuzzy-sections: DepthSections.min_depth_IV, the least depth in section IV; no return reads DepthSections&apos; range_max (default 8 m). Updated as DepthSections updates it (every evaluation, or held for its update_period)" causality="input" variability="continuous" unit="m" start="8.0"/>
    <Float64 name="min_depth_V" valueReference="119" description="avoidance = fuzzy-sections: DepthSections.min_depth_V, the least depth in section V; no return reads DepthSections&apos; range_max (default 8 m). Updated as DepthSections updates it (every evaluation, or held for its update_period)" causality="input" variability="continuous" unit="m" start="8.0"/>
    <Float64 name="min_depth_VI" valueReference="120" description="avoidance = fuzzy-sections: DepthSections.min_depth_VI, the least depth in section VI; no return reads DepthSections&apos; range_max (default 8 m). Updated as DepthSections updates it (every evaluation, or held for its update_period)" causality="input" variability="continuous" unit="m" start="8.0"/>
    <Float64 name="occupied_I" valueReference="121" description="avoidance = fuzzy-sections: DepthSections.occupied_I, the fraction of section I&apos;s rays returning closer than its occupancy_distance (0 = free; no return counts as free); at most 0.05 reads as free" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="occupied_II" valueReference="122" description="avoidance = fuzzy-sections: DepthSections.occupied_II, the fraction of section II&apos;s rays returning closer than its occupancy_distance (0 = free; no return counts as free); at most 0.05 reads as free" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="occupied_III" valueReference="123" description="avoidance = fuzzy-sections: DepthSections.occupied_III, the fraction of section III&apos;s rays returning closer than its occupancy_distance (0 = free; no return counts as free); at most 0.05 reads as free" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="occupied_IV" valueReference="124" description="avoidance = fuzzy-sections: DepthSections.occupied_IV, the fraction of section IV&apos;s rays returning closer than its occupancy_distance (0 = free; no return counts as free); at most 0.05 reads as free" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="occupied_V" valueReference="125" description="avoidance = fuzzy-sections: DepthSections.occupied_V, the fraction of section V&apos;s rays returning closer than its occupancy_distance (0 = free; no return counts as free); at most 0.05 reads as free" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="occupied_VI" valueReference="126" description="avoidance = fuzzy-sections: DepthSections.occupied_VI, the fraction of section VI&apos;s rays returning closer than its occupancy_distance (0 = free; no return counts as free); at most 0.05 reads as free" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="camera_azimuth" valueReference="127" description="avoidance = fuzzy-sections: DepthSections.camera_azimuth, the optical axis&apos; azimuth (counter-clockwise from east): the roll correction acts across it" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="d_min" valueReference="128" description="Nearest detection over the eight rays (ProximitySensors.d_min); with no return on any ray feed the sensors&apos; max_range (any value &gt;= d_off means nothing near); finite, as every input" causality="input" variability="continuous" unit="m" start="5.0"/>
    <Float64 name="altitude_integral" valueReference="129" description="State: integral of the altitude error" causality="local" variability="continuous" initial="exact" unit="m.s" start="0.0"/>
    <Float64 name="force_x" valueReference="130" description="State: smoothed avoidance reference shift, x" causality="local" variability="continuous" initial="exact" unit="m" start="0.0"/>
    <Float64 name="force_y" valueReference="131" description="State: smoothed avoidance reference shift, y" causality="local" variability="continuous" initial="exact" unit="m" start="0.0"/>
    <Float64 name="climb" valueReference="132" description="State: avoidance = fuzzy-sections: how far the altitude reference has risen above the follow altitude (rises at fuzzy_climb_rate while the manoeuvre climbs, released with fuzzy_climb_release)" causality="local" variability="continuous" initial="exact" unit="m" start="0.0"/>
    <Float64 name="der(altitude_integral)" valueReference="133" description="Altitude error (anti-windup applied)" causality="local" variability="continuous" initial="calculated" unit="m" derivative="129"/>
    <Float64 name="der(force_x)" valueReference="134" description="Rate of the smoothed force, x" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="130"/>
    <Float64 name="der(force_y)" valueReference="135" description="Rate of the smoothed force, y" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="131"/>
    <Float64 name="der(climb)" valueReference="136" description="Rate of the climb" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="132"/>
    <Float64 name="rotor_speed_cmd_1" valueReference="137" description="Speed command of rotor 1 (&apos;+&apos;: front, body (+l, 0, 0); &apos;x&apos;: front-right, body (+c, -c, 0), c = l/sqrt(2); spins clockwise seen from above, the other way when rotor_1_clockwise = false; the plant&apos;s layout and spins must match this controller&apos;s)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="rotor_speed_cmd_2" valueReference="138" description="Speed command of rotor 2 (&apos;+&apos;: left, body (0, +l, 0); &apos;x&apos;: front-left, body (+c, +c, 0), c = l/sqrt(2); spins counter-clockwise seen from above, the other way when rotor_1_clockwise = false; the plant&apos;s layout and spins must match this controller&apos;s)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="rotor_speed_cmd_3" valueReference="139" description="Speed command of rotor 3 (&apos;+&apos;: back, body (-l, 0, 0); &apos;x&apos;: back-left, body (-c, +c, 0), c = l/sqrt(2); spins clockwise seen from above, the other way when rotor_1_clockwise = false; the plant&apos;s layout and spins must match this controller&apos;s)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="rotor_speed_cmd_4" valueReference="140" description="Speed command of rotor 4 (&apos;+&apos;: right, body (0, -l, 0); &apos;x&apos;: back-right, body (-c, -c, 0), c = l/sqrt(2); spins counter-clockwise seen from above, the other way when rotor_1_clockwise = false; the plant&apos;s layout and spins must match this controller&apos;s)" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="setpoint_x" valueReference="141" description="Virtual setpoint x" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="setpoint_y" valueReference="142" description="Virtual setpoint y" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="setpoint_z" valueReference="143" description="Virtual setpoint z" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="roll_des" valueReference="144" description="Desired roll" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pitch_des" valueReference="145" description="Desired pitch" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="yaw_des" valueReference="146" description="Desired yaw (the person&apos;s heading)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="thrust_cmd" valueReference="147" description="Collective thrust command" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="torque_x" valueReference="148" description="Roll torque command" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="torque_y" valueReference="149" description="Pitch torque command" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="torque_z" valueReference="150" description="Yaw torque command" causality="output" variability="continuous" initial="calculated" unit="N.m"/>
    <Float64 name="f_rep_x" valueReference="151" description="Raw repulsive component, x" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="f_rep_y" valueReference="152" description="Raw repulsive component, y" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="f_vor_x" valueReference="153" description="Raw vortex component, x" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="f_vor_y" valueReference="154" description="Raw vortex component, y" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="force_applied_x" valueReference="155" description="Avoidance shift applied to the reference, x (after blending, smoothing, saturation)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="force_applied_y" valueReference="156" description="Avoidance shift applied to the reference, y" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="blend_weight" valueReference="157" description="Blend weight w" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="error_x" valueReference="158" description="Tracking error to the setpoint, x" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="error_y" valueReference="159" description="Tracking error to the setpoint, y" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="error_z" valueReference="160" description="Tracking error to the setpoint, z" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="barrier" valueReference="161" description="Safety barrier h: the smallest distance from the vehicle center to a remembered obstacle point, less body_radius + safety_margin (d_min less that while the memory is empty)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="filter_correction" valueReference="162" description="Change the safety filter made to the commanded horizontal acceleration (0 with the filter off or inactive)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="accel_cmd_x" valueReference="163" description="Commanded horizontal acceleration after the safety filter, world x" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="accel_cmd_y" valueReference="164" description="Commanded horizontal acceleration after the safety filter, world y" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="avoidance_accel_x" valueReference="165" description="What the fuzzy-sections or apf avoidance added to the commanded acceleration ahead of the safety filter, world x (0 with vortex, whose effect is force_applied, or with avoidance off)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="avoidance_accel_y" valueReference="166" description="What the fuzzy-sections or apf avoidance added ahead of the safety filter, world y" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="avoidance_accel_z" valueReference="167" description="avoidance = fuzzy-sections: the climb k_T / m (seed 004 eq. 20, fuzzy_thrust_fraction g) added to the altitude loop&apos;s thrust (its integral holds meanwhile); 0 otherwise" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="fuzzy_manoeuvre" valueReference="168" description="avoidance = fuzzy-sections: seed 004&apos;s manoeuvre from the sections: 0 V free, 1 roll, 2 climb and roll, 3 climb (II free), 4 climb straight up (nothing free); negative when rolling left; 0 otherwise" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="ref_x" valueReference="169" description="Reference position, world ENU x (east). Guidance for a tracking-family FMU: horizontally the vehicle&apos;s own position and velocity with the safety-filtered acceleration as feed-forward (so the law&apos;s horizontal feedback is 0 and it flies the filtered acceleration); vertically the setpoint&apos;s altitude; the heading and its rate as the cascade&apos;s" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_y" valueReference="170" description="Reference position, world ENU y (north). Guidance for a tracking-family FMU: horizontally the vehicle&apos;s own position and velocity with the safety-filtered acceleration as feed-forward (so the law&apos;s horizontal feedback is 0 and it flies the filtered acceleration); vertically the setpoint&apos;s altitude; the heading and its rate as the cascade&apos;s" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_z" valueReference="171" description="Reference position, world ENU z (up). Guidance for a tracking-family FMU: horizontally the vehicle&apos;s own position and velocity with the safety-filtered acceleration as feed-forward (so the law&apos;s horizontal feedback is 0 and it flies the filtered acceleration); vertically the setpoint&apos;s altitude; the heading and its rate as the cascade&apos;s" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_vx" valueReference="172" description="Reference velocity, world ENU x. Guidance for a tracking-family FMU: horizontally the vehicle&apos;s own position and velocity with the safety-filtered acceleration as feed-forward (so the law&apos;s horizontal feedback is 0 and it flies the filtered acceleration); vertically the setpoint&apos;s altitude; the heading and its rate as the cascade&apos;s" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vy" valueReference="173" description="Reference velocity, world ENU y. Guidance for a tracking-family FMU: horizontally the vehicle&apos;s own position and velocity with the safety-filtered acceleration as feed-forward (so the law&apos;s horizontal feedback is 0 and it flies the filtered acceleration); vertically the setpoint&apos;s altitude; the heading and its rate as the cascade&apos;s" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vz" valueReference="174" description="Reference velocity, world ENU z. Guidance for a tracking-family FMU: horizontally the vehicle&apos;s own position and velocity with the safety-filtered acceleration as feed-forward (so the law&apos;s horizontal feedback is 0 and it flies the filtered acceleration); vertically the setpoint&apos;s altitude; the heading and its rate as the cascade&apos;s" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_ax" valueReference="175" description="Reference acceleration (feed-forward), world ENU x. Guidance for a tracking-family FMU: horizontally the vehicle&apos;s own position and velocity with the safety-filtered acceleration as feed-forward (so the law&apos;s horizontal feedback is 0 and it flies the filtered acceleration); vertically the setpoint&apos;s altitude; the heading and its rate as the cascade&apos;s" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_ay" valueReference="176" description="Reference acceleration (feed-forward), world ENU y. Guidance for a tracking-family FMU: horizontally the vehicle&apos;s own position and velocity with the safety-filtered acceleration as feed-forward (so the law&apos;s horizontal feedback is 0 and it flies the filtered acceleration); vertically the setpoint&apos;s altitude; the heading and its rate as the cascade&apos;s" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_az" valueReference="177" description="Reference acceleration (feed-forward), world ENU z. Guidance for a tracking-family FMU: horizontally the vehicle&apos;s own position and velocity with the safety-filtered acceleration as feed-forward (so the law&apos;s horizontal feedback is 0 and it flies the filtered acceleration); vertically the setpoint&apos;s altitude; the heading and its rate as the cascade&apos;s" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_jx" valueReference="178" description="Reference jerk, world ENU x (optional: leave 0 when the source has none). Guidance for a tracking-family FMU: horizontally the vehicle&apos;s own position and velocity with the safety-filtered acceleration as feed-forward (so the law&apos;s horizontal feedback is 0 and it flies the filtered acceleration); vertically the setpoint&apos;s altitude; the heading and its rate as the cascade&apos;s" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jy" valueReference="179" description="Reference jerk, world ENU y (optional: leave 0 when the source has none). Guidance for a tracking-family FMU: horizontally the vehicle&apos;s own position and velocity with the safety-filtered acceleration as feed-forward (so the law&apos;s horizontal feedback is 0 and it flies the filtered acceleration); vertically the setpoint&apos;s altitude; the heading and its rate as the cascade&apos;s" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jz" valueReference="180" description="Reference jerk, world ENU z (optional: leave 0 when the source has none). Guidance for a tracking-family FMU: horizontally the vehicle&apos;s own position and velocity with the safety-filtered acceleration as feed-forward (so the law&apos;s horizontal feedback is 0 and it flies the filtered acceleration); vertically the setpoint&apos;s altitude; the heading and its rate as the cascade&apos;s" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_yaw" valueReference="181" description="Reference heading: the ZYX yaw, counter-clockwise from world x (east) seen from above. Guidance for a tracking-family FMU: horizontally the vehicle&apos;s own position and velocity with the safety-filtered acceleration as feed-forward (so the law&apos;s horizontal feedback is 0 and it flies the filtered acceleration); vertically the setpoint&apos;s altitude; the heading and its rate as the cascade&apos;s" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="ref_yaw_rate" valueReference="182" description="Rate of ref_yaw. Guidance for a tracking-family FMU: horizontally the vehicle&apos;s own position and velocity with the safety-filtered acceleration as feed-forward (so the law&apos;s horizontal feedback is 0 and it flies the filtered acceleration); vertically the setpoint&apos;s altitude; the heading and its rate as the cascade&apos;s" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Boolean name="blocked" valueReference="183" description="The trail ahead leads through a gap narrower than 2 (body_radius + safety_margin), or the filter held the drone without progress for stall_time: the drone holds its position; changed at samples (CS) and time events (ME)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="memory_count" valueReference="184" description="Obstacle memory: the number of live points (memory_1 .. memory_count)" causality="local" variability="discrete" initial="calculated"/>
    <Int32 name="trail_head" valueReference="185" description="Trail: the ring slot of the newest crumb (0-based: trail_{head+1})" causality="local" variability="discrete" initial="calculated"/>
    <Int32 name="trail_count" valueReference="186" description="Trail: the number of crumbs laid" causality="local" variability="discrete" initial="calculated"/>
    <Float64 name="hold_x" valueReference="187" description="Blocked: where the drone holds, world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="hold_y" valueReference="188" description="Blocked: where the drone holds, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="stall_timer" valueReference="189" description="Blocked: how long the stall condition has held" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="blocked_timer" valueReference="190" description="Blocked: how long the drone has been blocked" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="update_time" valueReference="191" description="Time of the last discrete update" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Boolean name="avoidance_active" valueReference="192" description="Avoidance mode (hysteresis state), changed at samples (CS) and events (ME)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="rho" valueReference="193" description="Vortex direction: +1 counter-clockwise, -1 clockwise, chosen when avoidance engages" causality="local" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="switching_function" valueReference="194" description="Event indicator of the hysteresis: d_min - d_off while active, d_min - d_on otherwise" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <String name="layout" valueReference="195" description="Rotor layout of the mixer: &apos;+&apos; (rotor 1 on the nose, seed 000) or &apos;x&apos; (rotor 1 front-right, 45 deg off the nose); rotors count counter-clockwise seen from above; must be the plant&apos;s" causality="parameter" variability="fixed" initial="exact">
      <Start value="+"/>
    </String>
    <Boolean name="rotor_1_clockwise" valueReference="196" description="Mixer: rotors 1 and 3 spin clockwise seen from above, 2 and 4 counter-clockwise; false: the other way round; must be the plant&apos;s" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="memory_1_x" valueReference="197" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_1_y" valueReference="198" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_1_seen" valueReference="199" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_2_x" valueReference="200" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_2_y" valueReference="201" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_2_seen" valueReference="202" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_3_x" valueReference="203" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_3_y" valueReference="204" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_3_seen" valueReference="205" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_4_x" valueReference="206" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_4_y" valueReference="207" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_4_seen" valueReference="208" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_5_x" valueReference="209" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_5_y" valueReference="210" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_5_seen" valueReference="211" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_6_x" valueReference="212" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_6_y" valueReference="213" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_6_seen" valueReference="214" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_7_x" valueReference="215" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_7_y" valueReference="216" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_7_seen" valueReference="217" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_8_x" valueReference="218" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_8_y" valueReference="219" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_8_seen" valueReference="220" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_9_x" valueReference="221" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_9_y" valueReference="222" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_9_seen" valueReference="223" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_10_x" valueReference="224" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_10_y" valueReference="225" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_10_seen" valueReference="226" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_11_x" valueReference="227" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_11_y" valueReference="228" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_11_seen" valueReference="229" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_12_x" valueReference="230" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_12_y" valueReference="231" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_12_seen" valueReference="232" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_13_x" valueReference="233" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_13_y" valueReference="234" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_13_seen" valueReference="235" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_14_x" valueReference="236" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_14_y" valueReference="237" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_14_seen" valueReference="238" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_15_x" valueReference="239" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_15_y" valueReference="240" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_15_seen" valueReference="241" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_16_x" valueReference="242" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_16_y" valueReference="243" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_16_seen" valueReference="244" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_17_x" valueReference="245" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_17_y" valueReference="246" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_17_seen" valueReference="247" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_18_x" valueReference="248" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_18_y" valueReference="249" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_18_seen" valueReference="250" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_19_x" valueReference="251" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_19_y" valueReference="252" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_19_seen" valueReference="253" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_20_x" valueReference="254" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_20_y" valueReference="255" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_20_seen" valueReference="256" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_21_x" valueReference="257" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_21_y" valueReference="258" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_21_seen" valueReference="259" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_22_x" valueReference="260" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_22_y" valueReference="261" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_22_seen" valueReference="262" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_23_x" valueReference="263" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_23_y" valueReference="264" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_23_seen" valueReference="265" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_24_x" valueReference="266" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_24_y" valueReference="267" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_24_seen" valueReference="268" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_25_x" valueReference="269" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_25_y" valueReference="270" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_25_seen" valueReference="271" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_26_x" valueReference="272" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_26_y" valueReference="273" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_26_seen" valueReference="274" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_27_x" valueReference="275" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_27_y" valueReference="276" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_27_seen" valueReference="277" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_28_x" valueReference="278" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_28_y" valueReference="279" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_28_seen" valueReference="280" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_29_x" valueReference="281" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_29_y" valueReference="282" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_29_seen" valueReference="283" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_30_x" valueReference="284" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_30_y" valueReference="285" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_30_seen" valueReference="286" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_31_x" valueReference="287" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_31_y" valueReference="288" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_31_seen" valueReference="289" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_32_x" valueReference="290" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_32_y" valueReference="291" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_32_seen" valueReference="292" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_33_x" valueReference="293" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_33_y" valueReference="294" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_33_seen" valueReference="295" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_34_x" valueReference="296" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_34_y" valueReference="297" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_34_seen" valueReference="298" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_35_x" valueReference="299" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_35_y" valueReference="300" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_35_seen" valueReference="301" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_36_x" valueReference="302" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_36_y" valueReference="303" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_36_seen" valueReference="304" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_37_x" valueReference="305" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_37_y" valueReference="306" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_37_seen" valueReference="307" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_38_x" valueReference="308" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_38_y" valueReference="309" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_38_seen" valueReference="310" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_39_x" valueReference="311" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_39_y" valueReference="312" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_39_seen" valueReference="313" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_40_x" valueReference="314" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_40_y" valueReference="315" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_40_seen" valueReference="316" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_41_x" valueReference="317" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_41_y" valueReference="318" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_41_seen" valueReference="319" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_42_x" valueReference="320" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_42_y" valueReference="321" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_42_seen" valueReference="322" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_43_x" valueReference="323" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_43_y" valueReference="324" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_43_seen" valueReference="325" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_44_x" valueReference="326" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_44_y" valueReference="327" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_44_seen" valueReference="328" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_45_x" valueReference="329" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_45_y" valueReference="330" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_45_seen" valueReference="331" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_46_x" valueReference="332" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_46_y" valueReference="333" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_46_seen" valueReference="334" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_47_x" valueReference="335" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_47_y" valueReference="336" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_47_seen" valueReference="337" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_48_x" valueReference="338" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_48_y" valueReference="339" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_48_seen" valueReference="340" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_49_x" valueReference="341" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_49_y" valueReference="342" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_49_seen" valueReference="343" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_50_x" valueReference="344" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_50_y" valueReference="345" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_50_seen" valueReference="346" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_51_x" valueReference="347" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_51_y" valueReference="348" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_51_seen" valueReference="349" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_52_x" valueReference="350" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_52_y" valueReference="351" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_52_seen" valueReference="352" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_53_x" valueReference="353" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_53_y" valueReference="354" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_53_seen" valueReference="355" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_54_x" valueReference="356" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_54_y" valueReference="357" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_54_seen" valueReference="358" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_55_x" valueReference="359" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_55_y" valueReference="360" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_55_seen" valueReference="361" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_56_x" valueReference="362" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_56_y" valueReference="363" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_56_seen" valueReference="364" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_57_x" valueReference="365" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_57_y" valueReference="366" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_57_seen" valueReference="367" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_58_x" valueReference="368" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_58_y" valueReference="369" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_58_seen" valueReference="370" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_59_x" valueReference="371" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_59_y" valueReference="372" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_59_seen" valueReference="373" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_60_x" valueReference="374" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_60_y" valueReference="375" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_60_seen" valueReference="376" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_61_x" valueReference="377" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_61_y" valueReference="378" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_61_seen" valueReference="379" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_62_x" valueReference="380" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_62_y" valueReference="381" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_62_seen" valueReference="382" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_63_x" valueReference="383" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_63_y" valueReference="384" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_63_seen" valueReference="385" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_64_x" valueReference="386" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_64_y" valueReference="387" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_64_seen" valueReference="388" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_65_x" valueReference="389" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_65_y" valueReference="390" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_65_seen" valueReference="391" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_66_x" valueReference="392" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_66_y" valueReference="393" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_66_seen" valueReference="394" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_67_x" valueReference="395" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_67_y" valueReference="396" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_67_seen" valueReference="397" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_68_x" valueReference="398" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_68_y" valueReference="399" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_68_seen" valueReference="400" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_69_x" valueReference="401" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_69_y" valueReference="402" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_69_seen" valueReference="403" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_70_x" valueReference="404" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_70_y" valueReference="405" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_70_seen" valueReference="406" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_71_x" valueReference="407" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_71_y" valueReference="408" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_71_seen" valueReference="409" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_72_x" valueReference="410" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_72_y" valueReference="411" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_72_seen" valueReference="412" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_73_x" valueReference="413" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_73_y" valueReference="414" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_73_seen" valueReference="415" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_74_x" valueReference="416" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_74_y" valueReference="417" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_74_seen" valueReference="418" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_75_x" valueReference="419" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_75_y" valueReference="420" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_75_seen" valueReference="421" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_76_x" valueReference="422" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_76_y" valueReference="423" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_76_seen" valueReference="424" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_77_x" valueReference="425" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_77_y" valueReference="426" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_77_seen" valueReference="427" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_78_x" valueReference="428" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_78_y" valueReference="429" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_78_seen" valueReference="430" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_79_x" valueReference="431" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_79_y" valueReference="432" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_79_seen" valueReference="433" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_80_x" valueReference="434" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_80_y" valueReference="435" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_80_seen" valueReference="436" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_81_x" valueReference="437" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_81_y" valueReference="438" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_81_seen" valueReference="439" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_82_x" valueReference="440" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_82_y" valueReference="441" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_82_seen" valueReference="442" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_83_x" valueReference="443" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_83_y" valueReference="444" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_83_seen" valueReference="445" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_84_x" valueReference="446" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_84_y" valueReference="447" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_84_seen" valueReference="448" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_85_x" valueReference="449" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_85_y" valueReference="450" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_85_seen" valueReference="451" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_86_x" valueReference="452" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_86_y" valueReference="453" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_86_seen" valueReference="454" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_87_x" valueReference="455" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_87_y" valueReference="456" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_87_seen" valueReference="457" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_88_x" valueReference="458" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_88_y" valueReference="459" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_88_seen" valueReference="460" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_89_x" valueReference="461" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_89_y" valueReference="462" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_89_seen" valueReference="463" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_90_x" valueReference="464" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_90_y" valueReference="465" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_90_seen" valueReference="466" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_91_x" valueReference="467" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_91_y" valueReference="468" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_91_seen" valueReference="469" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_92_x" valueReference="470" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_92_y" valueReference="471" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_92_seen" valueReference="472" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_93_x" valueReference="473" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_93_y" valueReference="474" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_93_seen" valueReference="475" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_94_x" valueReference="476" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_94_y" valueReference="477" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_94_seen" valueReference="478" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_95_x" valueReference="479" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_95_y" valueReference="480" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_95_seen" valueReference="481" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_96_x" valueReference="482" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_96_y" valueReference="483" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_96_seen" valueReference="484" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_97_x" valueReference="485" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_97_y" valueReference="486" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_97_seen" valueReference="487" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_98_x" valueReference="488" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_98_y" valueReference="489" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_98_seen" valueReference="490" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_99_x" valueReference="491" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_99_y" valueReference="492" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_99_seen" valueReference="493" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_100_x" valueReference="494" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_100_y" valueReference="495" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_100_seen" valueReference="496" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_101_x" valueReference="497" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_101_y" valueReference="498" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_101_seen" valueReference="499" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_102_x" valueReference="500" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_102_y" valueReference="501" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_102_seen" valueReference="502" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_103_x" valueReference="503" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_103_y" valueReference="504" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_103_seen" valueReference="505" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_104_x" valueReference="506" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_104_y" valueReference="507" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_104_seen" valueReference="508" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_105_x" valueReference="509" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_105_y" valueReference="510" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_105_seen" valueReference="511" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_106_x" valueReference="512" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_106_y" valueReference="513" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_106_seen" valueReference="514" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_107_x" valueReference="515" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_107_y" valueReference="516" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_107_seen" valueReference="517" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_108_x" valueReference="518" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_108_y" valueReference="519" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_108_seen" valueReference="520" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_109_x" valueReference="521" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_109_y" valueReference="522" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_109_seen" valueReference="523" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_110_x" valueReference="524" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_110_y" valueReference="525" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_110_seen" valueReference="526" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_111_x" valueReference="527" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_111_y" valueReference="528" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_111_seen" valueReference="529" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_112_x" valueReference="530" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_112_y" valueReference="531" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_112_seen" valueReference="532" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_113_x" valueReference="533" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_113_y" valueReference="534" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_113_seen" valueReference="535" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_114_x" valueReference="536" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_114_y" valueReference="537" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_114_seen" valueReference="538" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_115_x" valueReference="539" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_115_y" valueReference="540" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_115_seen" valueReference="541" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_116_x" valueReference="542" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_116_y" valueReference="543" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_116_seen" valueReference="544" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_117_x" valueReference="545" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_117_y" valueReference="546" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_117_seen" valueReference="547" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_118_x" valueReference="548" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_118_y" valueReference="549" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_118_seen" valueReference="550" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_119_x" valueReference="551" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_119_y" valueReference="552" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_119_seen" valueReference="553" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_120_x" valueReference="554" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_120_y" valueReference="555" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_120_seen" valueReference="556" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_121_x" valueReference="557" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_121_y" valueReference="558" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_121_seen" valueReference="559" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_122_x" valueReference="560" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_122_y" valueReference="561" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_122_seen" valueReference="562" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_123_x" valueReference="563" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_123_y" valueReference="564" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_123_seen" valueReference="565" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_124_x" valueReference="566" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_124_y" valueReference="567" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_124_seen" valueReference="568" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_125_x" valueReference="569" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_125_y" valueReference="570" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_125_seen" valueReference="571" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_126_x" valueReference="572" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_126_y" valueReference="573" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_126_seen" valueReference="574" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_127_x" valueReference="575" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_127_y" valueReference="576" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_127_seen" valueReference="577" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="memory_128_x" valueReference="578" description="Obstacle memory: a remembered hit point, world x (live when its index &lt;= memory_count)" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_128_y" valueReference="579" description="Obstacle memory: a remembered hit point, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="memory_128_seen" valueReference="580" description="Obstacle memory: the time the point was last detected" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="trail_1_x" valueReference="581" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_1_y" valueReference="582" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_2_x" valueReference="583" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_2_y" valueReference="584" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_3_x" valueReference="585" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_3_y" valueReference="586" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_4_x" valueReference="587" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_4_y" valueReference="588" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_5_x" valueReference="589" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_5_y" valueReference="590" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_6_x" valueReference="591" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_6_y" valueReference="592" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_7_x" valueReference="593" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_7_y" valueReference="594" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_8_x" valueReference="595" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_8_y" valueReference="596" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_9_x" valueReference="597" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_9_y" valueReference="598" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_10_x" valueReference="599" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_10_y" valueReference="600" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_11_x" valueReference="601" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_11_y" valueReference="602" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_12_x" valueReference="603" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_12_y" valueReference="604" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_13_x" valueReference="605" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_13_y" valueReference="606" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_14_x" valueReference="607" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_14_y" valueReference="608" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_15_x" valueReference="609" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_15_y" valueReference="610" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_16_x" valueReference="611" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_16_y" valueReference="612" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_17_x" valueReference="613" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_17_y" valueReference="614" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_18_x" valueReference="615" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_18_y" valueReference="616" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_19_x" valueReference="617" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_19_y" valueReference="618" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_20_x" valueReference="619" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_20_y" valueReference="620" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_21_x" valueReference="621" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_21_y" valueReference="622" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_22_x" valueReference="623" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_22_y" valueReference="624" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_23_x" valueReference="625" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_23_y" valueReference="626" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_24_x" valueReference="627" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_24_y" valueReference="628" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_25_x" valueReference="629" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_25_y" valueReference="630" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_26_x" valueReference="631" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_26_y" valueReference="632" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_27_x" valueReference="633" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_27_y" valueReference="634" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_28_x" valueReference="635" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_28_y" valueReference="636" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_29_x" valueReference="637" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_29_y" valueReference="638" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_30_x" valueReference="639" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_30_y" valueReference="640" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_31_x" valueReference="641" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_31_y" valueReference="642" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_32_x" valueReference="643" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_32_y" valueReference="644" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_33_x" valueReference="645" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_33_y" valueReference="646" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_34_x" valueReference="647" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_34_y" valueReference="648" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_35_x" valueReference="649" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_35_y" valueReference="650" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_36_x" valueReference="651" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_36_y" valueReference="652" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_37_x" valueReference="653" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_37_y" valueReference="654" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_38_x" valueReference="655" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_38_y" valueReference="656" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_39_x" valueReference="657" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_39_y" valueReference="658" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_40_x" valueReference="659" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_40_y" valueReference="660" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_41_x" valueReference="661" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_41_y" valueReference="662" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_42_x" valueReference="663" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_42_y" valueReference="664" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_43_x" valueReference="665" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_43_y" valueReference="666" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_44_x" valueReference="667" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_44_y" valueReference="668" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_45_x" valueReference="669" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_45_y" valueReference="670" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_46_x" valueReference="671" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_46_y" valueReference="672" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_47_x" valueReference="673" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_47_y" valueReference="674" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_48_x" valueReference="675" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_48_y" valueReference="676" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_49_x" valueReference="677" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_49_y" valueReference="678" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_50_x" valueReference="679" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_50_y" valueReference="680" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_51_x" valueReference="681" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_51_y" valueReference="682" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_52_x" valueReference="683" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_52_y" valueReference="684" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_53_x" valueReference="685" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_53_y" valueReference="686" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_54_x" valueReference="687" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_54_y" valueReference="688" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_55_x" valueReference="689" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_55_y" valueReference="690" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_56_x" valueReference="691" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_56_y" valueReference="692" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_57_x" valueReference="693" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_57_y" valueReference="694" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_58_x" valueReference="695" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_58_y" valueReference="696" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_59_x" valueReference="697" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_59_y" valueReference="698" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_60_x" valueReference="699" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_60_y" valueReference="700" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_61_x" valueReference="701" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_61_y" valueReference="702" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_62_x" valueReference="703" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_62_y" valueReference="704" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_63_x" valueReference="705" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_63_y" valueReference="706" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_64_x" valueReference="707" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_64_y" valueReference="708" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_65_x" valueReference="709" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_65_y" valueReference="710" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_66_x" valueReference="711" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_66_y" valueReference="712" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_67_x" valueReference="713" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_67_y" valueReference="714" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_68_x" valueReference="715" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_68_y" valueReference="716" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_69_x" valueReference="717" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_69_y" valueReference="718" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_70_x" valueReference="719" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_70_y" valueReference="720" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_71_x" valueReference="721" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_71_y" valueReference="722" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_72_x" valueReference="723" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_72_y" valueReference="724" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_73_x" valueReference="725" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_73_y" valueReference="726" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_74_x" valueReference="727" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_74_y" valueReference="728" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_75_x" valueReference="729" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_75_y" valueReference="730" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_76_x" valueReference="731" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_76_y" valueReference="732" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_77_x" valueReference="733" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_77_y" valueReference="734" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_78_x" valueReference="735" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_78_y" valueReference="736" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_79_x" valueReference="737" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_79_y" valueReference="738" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_80_x" valueReference="739" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_80_y" valueReference="740" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_81_x" valueReference="741" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_81_y" valueReference="742" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_82_x" valueReference="743" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_82_y" valueReference="744" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_83_x" valueReference="745" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_83_y" valueReference="746" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_84_x" valueReference="747" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_84_y" valueReference="748" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_85_x" valueReference="749" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_85_y" valueReference="750" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_86_x" valueReference="751" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_86_y" valueReference="752" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_87_x" valueReference="753" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_87_y" valueReference="754" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_88_x" valueReference="755" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_88_y" valueReference="756" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_89_x" valueReference="757" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_89_y" valueReference="758" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_90_x" valueReference="759" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_90_y" valueReference="760" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_91_x" valueReference="761" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_91_y" valueReference="762" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_92_x" valueReference="763" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_92_y" valueReference="764" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_93_x" valueReference="765" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_93_y" valueReference="766" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_94_x" valueReference="767" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_94_y" valueReference="768" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_95_x" valueReference="769" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_95_y" valueReference="770" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_96_x" valueReference="771" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_96_y" valueReference="772" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_97_x" valueReference="773" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_97_y" valueReference="774" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_98_x" valueReference="775" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_98_y" valueReference="776" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_99_x" valueReference="777" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_99_y" valueReference="778" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_100_x" valueReference="779" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_100_y" valueReference="780" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_101_x" valueReference="781" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_101_y" valueReference="782" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_102_x" valueReference="783" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_102_y" valueReference="784" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_103_x" valueReference="785" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_103_y" valueReference="786" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_104_x" valueReference="787" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_104_y" valueReference="788" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_105_x" valueReference="789" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_105_y" valueReference="790" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_106_x" valueReference="791" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_106_y" valueReference="792" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_107_x" valueReference="793" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_107_y" valueReference="794" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_108_x" valueReference="795" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_108_y" valueReference="796" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_109_x" valueReference="797" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_109_y" valueReference="798" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_110_x" valueReference="799" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_110_y" valueReference="800" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_111_x" valueReference="801" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_111_y" valueReference="802" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_112_x" valueReference="803" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_112_y" valueReference="804" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_113_x" valueReference="805" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_113_y" valueReference="806" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_114_x" valueReference="807" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_114_y" valueReference="808" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_115_x" valueReference="809" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_115_y" valueReference="810" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_116_x" valueReference="811" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_116_y" valueReference="812" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_117_x" valueReference="813" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_117_y" valueReference="814" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_118_x" valueReference="815" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_118_y" valueReference="816" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_119_x" valueReference="817" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_119_y" valueReference="818" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_120_x" valueReference="819" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_120_y" valueReference="820" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_121_x" valueReference="821" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_121_y" valueReference="822" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_122_x" valueReference="823" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_122_y" valueReference="824" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_123_x" valueReference="825" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_123_y" valueReference="826" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_124_x" valueReference="827" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_124_y" valueReference="828" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_125_x" valueReference="829" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_125_y" valueReference="830" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_126_x" valueReference="831" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_126_y" valueReference="832" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_127_x" valueReference="833" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_127_y" valueReference="834" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_128_x" valueReference="835" description="Person&apos;s trail: a crumb (ring slot; the newest is trail_head), world x" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="trail_128_y" valueReference="836" description="Person&apos;s trail: a crumb, world y" causality="local" variability="discrete" initial="calculated" unit="m"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="137" dependencies="63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
    <Output valueReference="138" dependencies="63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
    <Output valueReference="139" dependencies="63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
    <Output valueReference="140" dependencies="63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 129 130 131 132"/>
    <Output valueReference="141" dependencies="76 81"/>
    <Output valueReference="142" dependencies="77 81"/>
    <Output valueReference="143" dependencies="78 132"/>
    <Output valueReference="144" dependencies="63 64 66 67 69 70 71 72 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 130 131"/>
    <Output valueReference="145" dependencies="63 64 66 67 69 70 71 72 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 130 131"/>
    <Output valueReference="146" dependencies="81"/>
    <Output valueReference="147" dependencies="65 68 69 70 71 72 78 124 125 126 129 132"/>
    <Output valueReference="148" dependencies="63 64 66 67 69 70 71 72 73 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 130 131"/>
    <Output valueReference="149" dependencies="63 64 66 67 69 70 71 72 74 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 130 131"/>
    <Output valueReference="150" dependencies="69 70 71 72 75 81 82"/>
    <Output valueReference="151" dependencies="63 64 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113"/>
    <Output valueReference="152" dependencies="63 64 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113"/>
    <Output valueReference="153" dependencies="63 64 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113"/>
    <Output valueReference="154" dependencies="63 64 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113"/>
    <Output valueReference="155" dependencies="63 64 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 128 130 131"/>
    <Output valueReference="156" dependencies="63 64 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 128 130 131"/>
    <Output valueReference="157" dependencies="128"/>
    <Output valueReference="158" dependencies="63 76 81"/>
    <Output valueReference="159" dependencies="64 77 81"/>
    <Output valueReference="160" dependencies="65 78 132"/>
    <Output valueReference="161" dependencies="128"/>
    <Output valueReference="162" dependencies="63 64 66 67 69 70 71 72 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 122 125 127 130 131"/>
    <Output valueReference="163" dependencies="63 64 66 67 69 70 71 72 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 130 131"/>
    <Output valueReference="164" dependencies="63 64 66 67 69 70 71 72 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 130 131"/>
    <Output valueReference="165" dependencies="63 64 66 67 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 130 131"/>
    <Output valueReference="166" dependencies="63 64 66 67 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 130 131"/>
    <Output valueReference="167" dependencies="124 125 126"/>
    <Output valueReference="168" dependencies="115 117 118 120 121 122 123 124 125 126"/>
    <Output valueReference="169" dependencies="63"/>
    <Output valueReference="170" dependencies="64"/>
    <Output valueReference="171" dependencies="78 132"/>
    <Output valueReference="172" dependencies="66"/>
    <Output valueReference="173" dependencies="67"/>
    <Output valueReference="174" dependencies=""/>
    <Output valueReference="175" dependencies="63 64 66 67 69 70 71 72 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 130 131"/>
    <Output valueReference="176" dependencies="63 64 66 67 69 70 71 72 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 130 131"/>
    <Output valueReference="177" dependencies="124 125 126"/>
    <Output valueReference="178" dependencies=""/>
    <Output valueReference="179" dependencies=""/>
    <Output valueReference="180" dependencies=""/>
    <Output valueReference="181" dependencies="81"/>
    <Output valueReference="182" dependencies="82"/>
    <Output valueReference="183" dependencies=""/>
    <Output valueReference="192" dependencies=""/>
    <ContinuousStateDerivative valueReference="133" dependencies="65 68 70 71 78 124 125 126 129 132"/>
    <ContinuousStateDerivative valueReference="134" dependencies="63 64 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 128 130"/>
    <ContinuousStateDerivative valueReference="135" dependencies="63 64 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 128 131"/>
    <ContinuousStateDerivative valueReference="136" dependencies="124 125 126 132"/>
    <InitialUnknown valueReference="133" dependencies="4 5 6 7 8 28 29 34 36 37 39 50 51 65 68 70 71 78 124 125 126 129 132 195"/>
    <InitialUnknown valueReference="134" dependencies="18 19 20 21 22 23 24 25 26 39 50 51 59 63 64 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 128 130 195"/>
    <InitialUnknown valueReference="135" dependencies="18 19 20 21 22 23 24 25 26 39 50 51 59 63 64 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 128 131 195"/>
    <InitialUnknown valueReference="136" dependencies="29 39 50 51 53 54 55 56 124 125 126 132 195"/>
    <InitialUnknown valueReference="137" dependencies="2 3 4 5 6 7 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 27 28 29 30 31 32 33 34 35 36 37 38 39 48 49 50 51 52 53 57 58 59 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 129 130 131 132 195 196"/>
    <InitialUnknown valueReference="138" dependencies="2 3 4 5 6 7 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 27 28 29 30 31 32 33 34 35 36 37 38 39 48 49 50 51 52 53 57 58 59 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 129 130 131 132 195 196"/>
    <InitialUnknown valueReference="139" dependencies="2 3 4 5 6 7 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 27 28 29 30 31 32 33 34 35 36 37 38 39 48 49 50 51 52 53 57 58 59 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 129 130 131 132 195 196"/>
    <InitialUnknown valueReference="140" dependencies="2 3 4 5 6 7 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 27 28 29 30 31 32 33 34 35 36 37 38 39 48 49 50 51 52 53 57 58 59 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 129 130 131 132 195 196"/>
    <InitialUnknown valueReference="141" dependencies="2 3 39 51 76 81 195"/>
    <InitialUnknown valueReference="142" dependencies="2 3 39 51 77 81 195"/>
    <InitialUnknown valueReference="143" dependencies="4 39 51 78 132 195"/>
    <InitialUnknown valueReference="144" dependencies="2 3 9 10 11 12 18 19 20 21 22 23 24 27 28 29 38 39 50 51 52 53 57 58 59 61 62 63 64 66 67 69 70 71 72 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 130 131 195"/>
    <InitialUnknown valueReference="145" dependencies="2 3 9 10 11 12 18 19 20 21 22 23 24 27 29 38 39 50 51 52 53 57 58 59 61 62 63 64 66 67 69 70 71 72 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 130 131 195"/>
    <InitialUnknown valueReference="146" dependencies="39 51 81 195"/>
    <InitialUnknown valueReference="147" dependencies="4 5 6 7 28 29 34 36 37 39 50 51 53 65 68 69 70 71 72 78 124 125 126 129 132 195"/>
    <InitialUnknown valueReference="148" dependencies="2 3 9 10 11 12 13 14 18 19 20 21 22 23 24 27 29 30 38 39 50 51 52 53 57 58 59 61 62 63 64 66 67 69 70 71 72 73 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 130 131 195"/>
    <InitialUnknown valueReference="149" dependencies="2 3 9 10 11 12 13 14 18 19 20 21 22 23 24 27 29 31 38 39 50 51 52 53 57 58 59 61 62 63 64 66 67 69 70 71 72 74 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 130 131 195"/>
    <InitialUnknown valueReference="150" dependencies="15 16 17 32 39 48 49 51 69 70 71 72 75 81 82 195"/>
    <InitialUnknown valueReference="151" dependencies="18 20 21 39 50 51 63 64 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 195"/>
    <InitialUnknown valueReference="152" dependencies="18 20 21 39 50 51 63 64 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 195"/>
    <InitialUnknown valueReference="153" dependencies="19 20 21 39 50 51 63 64 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 195"/>
    <InitialUnknown valueReference="154" dependencies="19 20 21 39 50 51 63 64 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 195"/>
    <InitialUnknown valueReference="155" dependencies="18 19 20 21 22 23 24 27 39 50 51 59 61 62 63 64 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 128 130 131 195"/>
    <InitialUnknown valueReference="156" dependencies="18 19 20 21 22 23 24 27 39 50 51 59 61 62 63 64 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 128 130 131 195"/>
    <InitialUnknown valueReference="157" dependencies="22 23 24 39 51 59 128 195"/>
    <InitialUnknown valueReference="158" dependencies="2 3 39 51 63 76 81 195"/>
    <InitialUnknown valueReference="159" dependencies="2 3 39 51 64 77 81 195"/>
    <InitialUnknown valueReference="160" dependencies="4 39 51 65 78 132 195"/>
    <InitialUnknown valueReference="161" dependencies="39 40 41 51 128 195"/>
    <InitialUnknown valueReference="162" dependencies="2 3 9 10 11 12 18 19 20 21 22 27 29 38 39 50 51 52 57 58 61 62 63 64 66 67 69 70 71 72 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 122 125 127 130 131 195"/>
    <InitialUnknown valueReference="163" dependencies="2 3 9 10 11 12 18 19 20 21 22 23 24 27 29 38 39 50 51 52 57 58 59 61 62 63 64 66 67 69 70 71 72 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 130 131 195"/>
    <InitialUnknown valueReference="164" dependencies="2 3 9 10 11 12 18 19 20 21 22 23 24 27 29 38 39 50 51 52 57 58 59 61 62 63 64 66 67 69 70 71 72 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 130 131 195"/>
    <InitialUnknown valueReference="165" dependencies="2 3 9 10 12 27 29 39 50 51 52 57 58 61 62 63 64 66 67 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 130 131 195"/>
    <InitialUnknown valueReference="166" dependencies="2 3 9 10 12 27 29 39 50 51 52 57 58 61 62 63 64 66 67 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 130 131 195"/>
    <InitialUnknown valueReference="167" dependencies="29 39 50 51 53 124 125 126 195"/>
    <InitialUnknown valueReference="168" dependencies="39 50 51 115 117 118 120 121 122 123 124 125 126 195"/>
    <InitialUnknown valueReference="169" dependencies="39 51 63 195"/>
    <InitialUnknown valueReference="170" dependencies="39 51 64 195"/>
    <InitialUnknown valueReference="171" dependencies="4 39 51 78 132 195"/>
    <InitialUnknown valueReference="172" dependencies="39 51 66 195"/>
    <InitialUnknown valueReference="173" dependencies="39 51 67 195"/>
    <InitialUnknown valueReference="174" dependencies="39 51 195"/>
    <InitialUnknown valueReference="175" dependencies="2 3 9 10 11 12 18 19 20 21 22 23 24 27 29 38 39 50 51 52 57 58 59 61 62 63 64 66 67 69 70 71 72 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 130 131 195"/>
    <InitialUnknown valueReference="176" dependencies="2 3 9 10 11 12 18 19 20 21 22 23 24 27 29 38 39 50 51 52 57 58 59 61 62 63 64 66 67 69 70 71 72 76 77 79 80 81 82 83 84 85 86 87 88 89 90 91 92 94 95 97 98 100 101 103 104 106 107 109 110 112 113 115 117 118 120 121 122 123 124 125 126 127 128 130 131 195"/>
    <InitialUnknown valueReference="177" dependencies="29 39 50 51 53 124 125 126 195"/>
    <InitialUnknown valueReference="178" dependencies="39 51 195"/>
    <InitialUnknown valueReference="179" dependencies="39 51 195"/>
    <InitialUnknown valueReference="180" dependencies="39 51 195"/>
    <InitialUnknown valueReference="181" dependencies="39 51 81 195"/>
    <InitialUnknown valueReference="182" dependencies="39 48 49 51 82 195"/>
    <InitialUnknown valueReference="183" dependencies="39 51 195"/>
    <InitialUnknown valueReference="192" dependencies="39 51 195"/>
    <EventIndicator valueReference="194" dependencies="128"/>
  </ModelStructure>
</fmiModelDescription>
