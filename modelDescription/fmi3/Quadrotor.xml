<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Quadrotor" instantiationToken="{e871a04a-37e4-e8dc-1750-6af8ae25b69d}" description="Quadrotor plant: rigid body, four rotors with first-order motor lag (&apos;+&apos; or &apos;x&apos; layout), drag, wind, ground contact, optional ground/ceiling effect" generationTool="quadfmu 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="Quadrotor" needsCompletedIntegratorStep="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true"/>
  <CoSimulation modelIdentifier="Quadrotor" canHandleVariableCommunicationStepSize="true" hasEventMode="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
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
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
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
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes, initialization and event handling"/>
    <Category name="logStatusWarning" description="Calls that return Warning"/>
    <Category name="logStatusError" description="Calls that return Error or Fatal, with the reason"/>
    <Category name="logAll" description="Every call, with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-8" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="internal_step" valueReference="1" description="Co-Simulation: fixed step of the internal RK4 solver (ignored in Model Exchange, and by sampled models, which step at their sample period)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" max="0.1" start="0.001"/>
    <Float64 name="mass" valueReference="2" description="Vehicle mass (Iris, PX4 iris.sdf)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.001" max="1000.0" start="1.5"/>
    <Float64 name="Ixx" valueReference="3" description="Moment of inertia about body x (Iris, PX4 iris.sdf)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-9" max="1000.0" start="0.029125"/>
    <Float64 name="Iyy" valueReference="4" description="Moment of inertia about body y (Iris, PX4 iris.sdf)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-9" max="1000.0" start="0.029125"/>
    <Float64 name="Izz" valueReference="5" description="Moment of inertia about body z (Iris, PX4 iris.sdf)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-9" max="1000.0" start="0.055225"/>
    <Float64 name="arm_length" valueReference="6" description="Distance l from the center to each rotor axis" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10.0" start="0.255"/>
    <Float64 name="k_f" valueReference="7" description="Rotor thrust coefficient, T_i = k_f w_i^2 (PX4 motorConstant)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/rad2" min="1e-12" max="1.0" start="5.84e-6"/>
    <Float64 name="k_m" valueReference="8" description="Rotor drag-torque coefficient, tau_i = k_m w_i^2 (PX4 momentConstant x k_f)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s2/rad2" min="0.0" max="1.0" start="3.5039999999999996e-7"/>
    <Float64 name="tau_motor" valueReference="9" description="Motor time constant of the first-order speed lag (PX4 timeConstantUp)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0001" max="10.0" start="0.0125"/>
    <Float64 name="w_min" valueReference="10" description="Minimum rotor speed" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.0" max="100000.0" start="0.0"/>
    <Float64 name="w_max" valueReference="11" description="Maximum rotor speed (PX4 maxRotVelocity); must exceed w_min" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.0" max="100000.0" start="1100.0"/>
    <Float64 name="drag_x" valueReference="12" description="Linear air drag along body x (assumed value)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000.0" start="0.25"/>
    <Float64 name="drag_y" valueReference="13" description="Linear air drag along body y (assumed value)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000.0" start="0.25"/>
    <Float64 name="drag_z" valueReference="14" description="Linear air drag along body z (assumed value)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000.0" start="0.3"/>
    <Float64 name="g" valueReference="15" description="Gravitational acceleration (standard gravity)" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0.0" max="100.0" start="9.80665"/>
    <Boolean name="ground_effect" valueReference="16" description="Apply seed 001&apos;s multirotor ground effect to the thrust" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="ceiling_effect" valueReference="17" description="Apply seed 001&apos;s ceiling effect to the thrust" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="rotor_radius" valueReference="18" description="Rotor radius rho for ground/ceiling effect (10-inch propeller)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="5.0" start="0.127"/>
    <Float64 name="rotor_spacing" valueReference="19" description="Distance d between adjacent rotor centers for the ground effect" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10.0" start="0.3606244584051393"/>
    <Float64 name="ceiling_height" valueReference="20" description="Height of the ceiling for the ceiling effect (seed 001: 10 m)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="10000.0" start="10.0"/>
    <Float64 name="ceiling_k1" valueReference="21" description="Ceiling-effect constant k1 (seed 001, Sanchez-Cuevas 2017)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.001" max="1000.0" start="6.924"/>
    <Float64 name="ceiling_k2" valueReference="22" description="Ceiling-effect constant k2 (seed 001, Sanchez-Cuevas 2017)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="1000.0" start="3.782"/>
    <Float64 name="k_norm" valueReference="23" description="Gain of the quaternion norm stabilization k_norm (1 - |q|^2) q" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="1000.0" start="1.0"/>
    <Float64 name="rotor_speed_cmd_1" valueReference="24" description="Speed command of rotor 1 (&apos;+&apos;: front, body (+l, 0, 0); &apos;x&apos;: front-right, body (+c, -c, 0), c = l/sqrt(2); spins clockwise seen from above, the other way when rotor_1_clockwise = false) (FollowController.rotor_speed_cmd_1)" causality="input" variability="continuous" unit="rad/s" start="793.5413246354027"/>
    <Float64 name="rotor_speed_cmd_2" valueReference="25" description="Speed command of rotor 2 (&apos;+&apos;: left, body (0, +l, 0); &apos;x&apos;: front-left, body (+c, +c, 0), c = l/sqrt(2); spins counter-clockwise seen from above, the other way when rotor_1_clockwise = false) (FollowController.rotor_speed_cmd_2)" causality="input" variability="continuous" unit="rad/s" start="793.5413246354027"/>
    <Float64 name="rotor_speed_cmd_3" valueReference="26" description="Speed command of rotor 3 (&apos;+&apos;: back, body (-l, 0, 0); &apos;x&apos;: back-left, body (-c, +c, 0), c = l/sqrt(2); spins clockwise seen from above, the other way when rotor_1_clockwise = false) (FollowController.rotor_speed_cmd_3)" causality="input" variability="continuous" unit="rad/s" start="793.5413246354027"/>
    <Float64 name="rotor_speed_cmd_4" valueReference="27" description="Speed command of rotor 4 (&apos;+&apos;: right, body (0, -l, 0); &apos;x&apos;: back-right, body (-c, -c, 0), c = l/sqrt(2); spins counter-clockwise seen from above, the other way when rotor_1_clockwise = false) (FollowController.rotor_speed_cmd_4)" causality="input" variability="continuous" unit="rad/s" start="793.5413246354027"/>
    <Float64 name="force_ext_x" valueReference="28" description="External force on the vehicle, world x (east)" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="force_ext_y" valueReference="29" description="External force on the vehicle, world y (north)" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="force_ext_z" valueReference="30" description="External force on the vehicle, world z (up)" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="torque_ext_x" valueReference="31" description="External torque, body x (forward)" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="torque_ext_y" valueReference="32" description="External torque, body y (left)" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="torque_ext_z" valueReference="33" description="External torque, body z (up)" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="wind_x" valueReference="34" description="Wind velocity, world x" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="wind_y" valueReference="35" description="Wind velocity, world y" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="wind_z" valueReference="36" description="Wind velocity, world z" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="x" valueReference="37" description="Vehicle position, world ENU x (east)" causality="output" variability="continuous" initial="exact" unit="m" start="0.0"/>
    <Float64 name="y" valueReference="38" description="Vehicle position, world ENU y (north)" causality="output" variability="continuous" initial="exact" unit="m" start="0.0"/>
    <Float64 name="z" valueReference="39" description="Vehicle position, world ENU z (up)" causality="output" variability="continuous" initial="exact" unit="m" start="1.5"/>
    <Float64 name="vx" valueReference="40" description="Vehicle velocity, world ENU x" causality="output" variability="continuous" initial="exact" unit="m/s" start="0.0"/>
    <Float64 name="vy" valueReference="41" description="Vehicle velocity, world ENU y" causality="output" variability="continuous" initial="exact" unit="m/s" start="0.0"/>
    <Float64 name="vz" valueReference="42" description="Vehicle velocity, world ENU z" causality="output" variability="continuous" initial="exact" unit="m/s" start="0.0"/>
    <Float64 name="qw" valueReference="43" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component w" causality="output" variability="continuous" initial="exact" unit="1" start="1.0"/>
    <Float64 name="qx" valueReference="44" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component x" causality="output" variability="continuous" initial="exact" unit="1" start="0.0"/>
    <Float64 name="qy" valueReference="45" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component y" causality="output" variability="continuous" initial="exact" unit="1" start="0.0"/>
    <Float64 name="qz" valueReference="46" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component z" causality="output" variability="continuous" initial="exact" unit="1" start="0.0"/>
    <Float64 name="p" valueReference="47" description="Angular rate about body FLU x (forward, roll rate), in the body frame" causality="output" variability="continuous" initial="exact" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="q" valueReference="48" description="Angular rate about body FLU y (left, pitch rate), in the body frame" causality="output" variability="continuous" initial="exact" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="r" valueReference="49" description="Angular rate about body FLU z (up, yaw rate), in the body frame" causality="output" variability="continuous" initial="exact" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="rotor_speed_1" valueReference="50" description="Speed of rotor 1 (&apos;+&apos;: front, body (+l, 0, 0); &apos;x&apos;: front-right, body (+c, -c, 0), c = l/sqrt(2); spins clockwise seen from above, the other way when rotor_1_clockwise = false)" causality="output" variability="continuous" initial="exact" unit="rad/s" nominal="1000.0" start="793.5413246354027"/>
    <Float64 name="rotor_speed_2" valueReference="51" description="Speed of rotor 2 (&apos;+&apos;: left, body (0, +l, 0); &apos;x&apos;: front-left, body (+c, +c, 0), c = l/sqrt(2); spins counter-clockwise seen from above, the other way when rotor_1_clockwise = false)" causality="output" variability="continuous" initial="exact" unit="rad/s" nominal="1000.0" start="793.5413246354027"/>
    <Float64 name="rotor_speed_3" valueReference="52" description="Speed of rotor 3 (&apos;+&apos;: back, body (-l, 0, 0); &apos;x&apos;: back-left, body (-c, +c, 0), c = l/sqrt(2); spins clockwise seen from above, the other way when rotor_1_clockwise = false)" causality="output" variability="continuous" initial="exact" unit="rad/s" nominal="1000.0" start="793.5413246354027"/>
    <Float64 name="rotor_speed_4" valueReference="53" description="Speed of rotor 4 (&apos;+&apos;: right, body (0, -l, 0); &apos;x&apos;: back-right, body (-c, -c, 0), c = l/sqrt(2); spins counter-clockwise seen from above, the other way when rotor_1_clockwise = false)" causality="output" variability="continuous" initial="exact" unit="rad/s" nominal="1000.0" start="793.5413246354027"/>
    <Float64 name="der(x)" valueReference="54" description="Time derivative of x" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="37"/>
    <Float64 name="der(y)" valueReference="55" description="Time derivative of y" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="38"/>
    <Float64 name="der(z)" valueReference="56" description="Time derivative of z" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="39"/>
    <Float64 name="der(vx)" valueReference="57" description="Time derivative of vx" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="40"/>
    <Float64 name="der(vy)" valueReference="58" description="Time derivative of vy" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="41"/>
    <Float64 name="der(vz)" valueReference="59" description="Time derivative of vz" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="42"/>
    <Float64 name="der(qw)" valueReference="60" description="Time derivative of qw" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="43"/>
    <Float64 name="der(qx)" valueReference="61" description="Time derivative of qx" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="44"/>
    <Float64 name="der(qy)" valueReference="62" description="Time derivative of qy" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="45"/>
    <Float64 name="der(qz)" valueReference="63" description="Time derivative of qz" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="46"/>
    <Float64 name="der(p)" valueReference="64" description="Time derivative of p" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="47"/>
    <Float64 name="der(q)" valueReference="65" description="Time derivative of q" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="48"/>
    <Float64 name="der(r)" valueReference="66" description="Time derivative of r" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="49"/>
    <Float64 name="der(rotor_speed_1)" valueReference="67" description="Time derivative of rotor_speed_1" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="50"/>
    <Float64 name="der(rotor_speed_2)" valueReference="68" description="Time derivative of rotor_speed_2" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="51"/>
    <Float64 name="der(rotor_speed_3)" valueReference="69" description="Time derivative of rotor_speed_3" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="52"/>
    <Float64 name="der(rotor_speed_4)" valueReference="70" description="Time derivative of rotor_speed_4" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="53"/>
    <Float64 name="roll" valueReference="71" description="Roll angle phi (ZYX Euler)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pitch" valueReference="72" description="Pitch angle theta (ZYX Euler)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="yaw" valueReference="73" description="Yaw angle psi (ZYX Euler), in (-pi, pi]" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="thrust" valueReference="74" description="Total rotor thrust, including ground/ceiling effect" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="ax" valueReference="75" description="Acceleration, world x" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ay" valueReference="76" description="Acceleration, world y" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="az" valueReference="77" description="Acceleration, world z" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <String name="layout" valueReference="78" description="Rotor layout: &apos;+&apos; (rotor 1 on the nose, seed 000) or &apos;x&apos; (rotor 1 front-right, 45 deg off the nose); rotors count counter-clockwise seen from above, at arm_length from the center" causality="parameter" variability="fixed" initial="exact">
      <Start value="+"/>
    </String>
    <Boolean name="ground_contact" valueReference="79" description="The ground z = 0 holds the vehicle: it rests there level while the net force points down and lifts off when the free vertical acceleration becomes positive; a landing and a takeoff are state events (ME) or are checked after every internal step (CS). Off: nothing stops a fall" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="on_ground" valueReference="80" description="The vehicle rests on the ground (set by a touchdown, cleared by a takeoff)" causality="local" variability="discrete" initial="calculated"/>
    <Float64 name="contact_indicator" valueReference="81" description="Event indicator of the ground contact: the height z [m] in flight, the free vertical acceleration [m/s2] on the ground; a landing and a takeoff are its sign changes (1 with ground_contact off)" causality="local" variability="continuous" initial="calculated" unit="1"/>
    <Boolean name="rotor_1_clockwise" valueReference="82" description="Rotors 1 and 3 spin clockwise seen from above (their drag torque on the body is about +z), rotors 2 and 4 counter-clockwise; false: the other way round" causality="parameter" variability="fixed" initial="exact" start="true"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="37" dependencies="37"/>
    <Output valueReference="38" dependencies="38"/>
    <Output valueReference="39" dependencies="39"/>
    <Output valueReference="40" dependencies="40"/>
    <Output valueReference="41" dependencies="41"/>
    <Output valueReference="42" dependencies="42"/>
    <Output valueReference="43" dependencies="43"/>
    <Output valueReference="44" dependencies="44"/>
    <Output valueReference="45" dependencies="45"/>
    <Output valueReference="46" dependencies="46"/>
    <Output valueReference="47" dependencies="47"/>
    <Output valueReference="48" dependencies="48"/>
    <Output valueReference="49" dependencies="49"/>
    <Output valueReference="50" dependencies="50"/>
    <Output valueReference="51" dependencies="51"/>
    <Output valueReference="52" dependencies="52"/>
    <Output valueReference="53" dependencies="53"/>
    <Output valueReference="71" dependencies="43 44 45 46"/>
    <Output valueReference="72" dependencies="43 44 45 46"/>
    <Output valueReference="73" dependencies="43 44 45 46"/>
    <Output valueReference="74" dependencies="39 50 51 52 53"/>
    <Output valueReference="75" dependencies="28 34 35 36 39 40 41 42 43 44 45 46 50 51 52 53"/>
    <Output valueReference="76" dependencies="29 34 35 36 39 40 41 42 43 44 45 46 50 51 52 53"/>
    <Output valueReference="77" dependencies="30 34 35 36 39 40 41 42 43 44 45 46 50 51 52 53"/>
    <ContinuousStateDerivative valueReference="54" dependencies="40"/>
    <ContinuousStateDerivative valueReference="55" dependencies="41"/>
    <ContinuousStateDerivative valueReference="56" dependencies="42"/>
    <ContinuousStateDerivative valueReference="57" dependencies="28 34 35 36 39 40 41 42 43 44 45 46 50 51 52 53"/>
    <ContinuousStateDerivative valueReference="58" dependencies="29 34 35 36 39 40 41 42 43 44 45 46 50 51 52 53"/>
    <ContinuousStateDerivative valueReference="59" dependencies="30 34 35 36 39 40 41 42 43 44 45 46 50 51 52 53"/>
    <ContinuousStateDerivative valueReference="60" dependencies="43 44 45 46 47 48 49"/>
    <ContinuousStateDerivative valueReference="61" dependencies="43 44 45 46 47 48 49"/>
    <ContinuousStateDerivative valueReference="62" dependencies="43 44 45 46 47 48 49"/>
    <ContinuousStateDerivative valueReference="63" dependencies="43 44 45 46 47 48 49"/>
    <ContinuousStateDerivative valueReference="64" dependencies="31 39 48 49 50 51 52 53"/>
    <ContinuousStateDerivative valueReference="65" dependencies="32 39 47 49 50 51 52 53"/>
    <ContinuousStateDerivative valueReference="66" dependencies="33 47 48 50 51 52 53"/>
    <ContinuousStateDerivative valueReference="67" dependencies="24 50"/>
    <ContinuousStateDerivative valueReference="68" dependencies="25 51"/>
    <ContinuousStateDerivative valueReference="69" dependencies="26 52"/>
    <ContinuousStateDerivative valueReference="70" dependencies="27 53"/>
    <InitialUnknown valueReference="54" dependencies="2 7 12 13 15 18 34 35 36 39 40 41 42 43 45 46 78 79"/>
    <InitialUnknown valueReference="55" dependencies="2 7 12 13 15 18 34 35 36 39 40 41 42 43 45 46 78 79"/>
    <InitialUnknown valueReference="56" dependencies="2 7 12 13 15 18 34 35 36 39 40 41 42 43 45 46 78 79"/>
    <InitialUnknown valueReference="57" dependencies="2 7 12 13 14 15 16 17 18 19 20 21 22 28 34 35 36 39 40 41 42 43 44 45 46 50 51 52 53 78 79"/>
    <InitialUnknown valueReference="58" dependencies="2 7 12 13 14 15 16 17 18 19 20 21 22 29 34 35 36 39 40 41 42 43 44 45 46 50 51 52 53 78 79"/>
    <InitialUnknown valueReference="59" dependencies="2 7 12 13 14 15 16 17 18 19 20 21 22 30 34 35 36 39 40 41 42 43 44 45 46 50 51 52 53 78 79"/>
    <InitialUnknown valueReference="60" dependencies="2 7 12 13 15 18 23 34 35 36 39 40 41 42 43 44 45 46 47 48 49 78 79"/>
    <InitialUnknown valueReference="61" dependencies="2 7 12 13 15 18 23 34 35 36 39 40 41 42 43 44 45 46 47 48 49 78 79"/>
    <InitialUnknown valueReference="62" dependencies="2 7 12 13 15 18 23 34 35 36 39 40 41 42 43 44 45 46 47 48 49 78 79"/>
    <InitialUnknown valueReference="63" dependencies="2 7 12 13 15 18 23 34 35 36 39 40 41 42 43 44 45 46 47 48 49 78 79"/>
    <InitialUnknown valueReference="64" dependencies="2 3 4 5 6 7 12 13 15 16 17 18 19 20 21 22 31 34 35 36 39 40 41 42 43 45 46 48 49 50 51 52 53 78 79"/>
    <InitialUnknown valueReference="65" dependencies="2 3 4 5 6 7 12 13 15 16 17 18 19 20 21 22 32 34 35 36 39 40 41 42 43 45 46 47 49 50 51 52 53 78 79"/>
    <InitialUnknown valueReference="66" dependencies="2 3 4 5 7 8 12 13 15 18 33 34 35 36 39 40 41 42 43 45 46 47 48 50 51 52 53 78 79 82"/>
    <InitialUnknown valueReference="67" dependencies="9 10 11 24 50 78"/>
    <InitialUnknown valueReference="68" dependencies="9 10 11 25 51 78"/>
    <InitialUnknown valueReference="69" dependencies="9 10 11 26 52 78"/>
    <InitialUnknown valueReference="70" dependencies="9 10 11 27 53 78"/>
    <InitialUnknown valueReference="71" dependencies="39 43 44 45 46 78"/>
    <InitialUnknown valueReference="72" dependencies="39 43 44 45 46 78"/>
    <InitialUnknown valueReference="73" dependencies="39 43 44 45 46 78"/>
    <InitialUnknown valueReference="74" dependencies="7 16 17 18 19 20 21 22 39 50 51 52 53 78"/>
    <InitialUnknown valueReference="75" dependencies="2 7 12 13 14 15 16 17 18 19 20 21 22 28 34 35 36 39 40 41 42 43 44 45 46 50 51 52 53 78 79"/>
    <InitialUnknown valueReference="76" dependencies="2 7 12 13 14 15 16 17 18 19 20 21 22 29 34 35 36 39 40 41 42 43 44 45 46 50 51 52 53 78 79"/>
    <InitialUnknown valueReference="77" dependencies="2 7 12 13 14 15 16 17 18 19 20 21 22 30 34 35 36 39 40 41 42 43 44 45 46 50 51 52 53 78 79"/>
    <EventIndicator valueReference="81" dependencies="30 34 35 36 39 40 41 42 43 44 45 46 50 51 52 53"/>
  </ModelStructure>
</fmiModelDescription>
