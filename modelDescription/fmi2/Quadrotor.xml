<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Quadrotor" guid="{e871a04a-37e4-e8dc-1750-6af8ae25b69d}" description="Quadrotor plant: rigid body, four rotors with first-order motor lag (&apos;+&apos; or &apos;x&apos; layout), drag, wind, ground contact, optional ground/ceiling effect" generationTool="quadfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="1">
  <ModelExchange modelIdentifier="Quadrotor" completedIntegratorStepNotNeeded="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="Quadrotor" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="internal_step" valueReference="1" description="Co-Simulation: fixed step of the internal RK4 solver (ignored in Model Exchange, and by sampled models, which step at their sample period)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="0.1" start="0.001"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="mass" valueReference="2" description="Vehicle mass (Iris, PX4 iris.sdf)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="Ixx" valueReference="3" description="Moment of inertia about body x (Iris, PX4 iris.sdf)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000.0" start="0.029125"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="Iyy" valueReference="4" description="Moment of inertia about body y (Iris, PX4 iris.sdf)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000.0" start="0.029125"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="Izz" valueReference="5" description="Moment of inertia about body z (Iris, PX4 iris.sdf)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000.0" start="0.055225"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="arm_length" valueReference="6" description="Distance l from the center to each rotor axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10.0" start="0.255"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="k_f" valueReference="7" description="Rotor thrust coefficient, T_i = k_f w_i^2 (PX4 motorConstant)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/rad2" min="1e-12" max="1.0" start="5.84e-6"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="k_m" valueReference="8" description="Rotor drag-torque coefficient, tau_i = k_m w_i^2 (PX4 momentConstant x k_f)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2/rad2" min="0.0" max="1.0" start="3.5039999999999996e-7"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="tau_motor" valueReference="9" description="Motor time constant of the first-order speed lag (PX4 timeConstantUp)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="10.0" start="0.0125"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="w_min" valueReference="10" description="Minimum rotor speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="w_max" valueReference="11" description="Maximum rotor speed (PX4 maxRotVelocity); must exceed w_min" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" max="100000.0" start="1100.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="drag_x" valueReference="12" description="Linear air drag along body x (assumed value)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000.0" start="0.25"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="drag_y" valueReference="13" description="Linear air drag along body y (assumed value)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000.0" start="0.25"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="drag_z" valueReference="14" description="Linear air drag along body z (assumed value)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="g" valueReference="15" description="Gravitational acceleration (standard gravity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" max="100.0" start="9.80665"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="ground_effect" valueReference="16" description="Apply seed 001&apos;s multirotor ground effect to the thrust" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="ceiling_effect" valueReference="17" description="Apply seed 001&apos;s ceiling effect to the thrust" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="rotor_radius" valueReference="18" description="Rotor radius rho for ground/ceiling effect (10-inch propeller)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="5.0" start="0.127"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="rotor_spacing" valueReference="19" description="Distance d between adjacent rotor centers for the ground effect" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10.0" start="0.3606244584051393"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="ceiling_height" valueReference="20" description="Height of the ceiling for the ceiling effect (seed 001: 10 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="10000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="ceiling_k1" valueReference="21" description="Ceiling-effect constant k1 (seed 001, Sanchez-Cuevas 2017)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.001" max="1000.0" start="6.924"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="ceiling_k2" valueReference="22" description="Ceiling-effect constant k2 (seed 001, Sanchez-Cuevas 2017)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1000.0" start="3.782"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="k_norm" valueReference="23" description="Gain of the quaternion norm stabilization k_norm (1 - |q|^2) q" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="rotor_speed_cmd_1" valueReference="24" description="Speed command of rotor 1 (&apos;+&apos;: front, body (+l, 0, 0); &apos;x&apos;: front-right, body (+c, -c, 0), c = l/sqrt(2); spins clockwise seen from above, the other way when rotor_1_clockwise = false) (FollowController.rotor_speed_cmd_1)" causality="input" variability="continuous">
      <Real unit="rad/s" start="793.5413246354027"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="rotor_speed_cmd_2" valueReference="25" description="Speed command of rotor 2 (&apos;+&apos;: left, body (0, +l, 0); &apos;x&apos;: front-left, body (+c, +c, 0), c = l/sqrt(2); spins counter-clockwise seen from above, the other way when rotor_1_clockwise = false) (FollowController.rotor_speed_cmd_2)" causality="input" variability="continuous">
      <Real unit="rad/s" start="793.5413246354027"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="rotor_speed_cmd_3" valueReference="26" description="Speed command of rotor 3 (&apos;+&apos;: back, body (-l, 0, 0); &apos;x&apos;: back-left, body (-c, +c, 0), c = l/sqrt(2); spins clockwise seen from above, the other way when rotor_1_clockwise = false) (FollowController.rotor_speed_cmd_3)" causality="input" variability="continuous">
      <Real unit="rad/s" start="793.5413246354027"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="rotor_speed_cmd_4" valueReference="27" description="Speed command of rotor 4 (&apos;+&apos;: right, body (0, -l, 0); &apos;x&apos;: back-right, body (-c, -c, 0), c = l/sqrt(2); spins counter-clockwise seen from above, the other way when rotor_1_clockwise = false) (FollowController.rotor_speed_cmd_4)" causality="input" variability="continuous">
      <Real unit="rad/s" start="793.5413246354027"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="force_ext_x" valueReference="28" description="External force on the vehicle, world x (east)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="force_ext_y" valueReference="29" description="External force on the vehicle, world y (north)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="force_ext_z" valueReference="30" description="External force on the vehicle, world z (up)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="torque_ext_x" valueReference="31" description="External torque, body x (forward)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="torque_ext_y" valueReference="32" description="External torque, body y (left)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="torque_ext_z" valueReference="33" description="External torque, body z (up)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="wind_x" valueReference="34" description="Wind velocity, world x" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="wind_y" valueReference="35" description="Wind velocity, world y" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="wind_z" valueReference="36" description="Wind velocity, world z" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="x" valueReference="37" description="Vehicle position, world ENU x (east)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="y" valueReference="38" description="Vehicle position, world ENU y (north)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="z" valueReference="39" description="Vehicle position, world ENU z (up)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="vx" valueReference="40" description="Vehicle velocity, world ENU x" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="vy" valueReference="41" description="Vehicle velocity, world ENU y" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="vz" valueReference="42" description="Vehicle velocity, world ENU z" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="qw" valueReference="43" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component w" causality="output" variability="continuous" initial="exact">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="qx" valueReference="44" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component x" causality="output" variability="continuous" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="qy" valueReference="45" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component y" causality="output" variability="continuous" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="qz" valueReference="46" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component z" causality="output" variability="continuous" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="p" valueReference="47" description="Angular rate about body FLU x (forward, roll rate), in the body frame" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="q" valueReference="48" description="Angular rate about body FLU y (left, pitch rate), in the body frame" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="r" valueReference="49" description="Angular rate about body FLU z (up, yaw rate), in the body frame" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="rotor_speed_1" valueReference="50" description="Speed of rotor 1 (&apos;+&apos;: front, body (+l, 0, 0); &apos;x&apos;: front-right, body (+c, -c, 0), c = l/sqrt(2); spins clockwise seen from above, the other way when rotor_1_clockwise = false)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" nominal="1000.0" start="793.5413246354027"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="rotor_speed_2" valueReference="51" description="Speed of rotor 2 (&apos;+&apos;: left, body (0, +l, 0); &apos;x&apos;: front-left, body (+c, +c, 0), c = l/sqrt(2); spins counter-clockwise seen from above, the other way when rotor_1_clockwise = false)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" nominal="1000.0" start="793.5413246354027"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="rotor_speed_3" valueReference="52" description="Speed of rotor 3 (&apos;+&apos;: back, body (-l, 0, 0); &apos;x&apos;: back-left, body (-c, +c, 0), c = l/sqrt(2); spins clockwise seen from above, the other way when rotor_1_clockwise = false)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" nominal="1000.0" start="793.5413246354027"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="rotor_speed_4" valueReference="53" description="Speed of rotor 4 (&apos;+&apos;: right, body (0, -l, 0); &apos;x&apos;: back-right, body (-c, -c, 0), c = l/sqrt(2); spins counter-clockwise seen from above, the other way when rotor_1_clockwise = false)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" nominal="1000.0" start="793.5413246354027"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="der(x)" valueReference="54" description="Time derivative of x" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="38"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="der(y)" valueReference="55" description="Time derivative of y" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="39"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="der(z)" valueReference="56" description="Time derivative of z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="40"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="der(vx)" valueReference="57" description="Time derivative of vx" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="41"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="der(vy)" valueReference="58" description="Time derivative of vy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="42"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="der(vz)" valueReference="59" description="Time derivative of vz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="43"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="der(qw)" valueReference="60" description="Time derivative of qw" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="44"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="der(qx)" valueReference="61" description="Time derivative of qx" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="45"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="der(qy)" valueReference="62" description="Time derivative of qy" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="46"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="der(qz)" valueReference="63" description="Time derivative of qz" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="47"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="der(p)" valueReference="64" description="Time derivative of p" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="48"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="der(q)" valueReference="65" description="Time derivative of q" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="49"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="der(r)" valueReference="66" description="Time derivative of r" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="50"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="der(rotor_speed_1)" valueReference="67" description="Time derivative of rotor_speed_1" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="51"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="der(rotor_speed_2)" valueReference="68" description="Time derivative of rotor_speed_2" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="52"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="der(rotor_speed_3)" valueReference="69" description="Time derivative of rotor_speed_3" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="53"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="der(rotor_speed_4)" valueReference="70" description="Time derivative of rotor_speed_4" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="54"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="roll" valueReference="71" description="Roll angle phi (ZYX Euler)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="pitch" valueReference="72" description="Pitch angle theta (ZYX Euler)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="yaw" valueReference="73" description="Yaw angle psi (ZYX Euler), in (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="thrust" valueReference="74" description="Total rotor thrust, including ground/ceiling effect" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="ax" valueReference="75" description="Acceleration, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="ay" valueReference="76" description="Acceleration, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="az" valueReference="77" description="Acceleration, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="layout" valueReference="78" description="Rotor layout: &apos;+&apos; (rotor 1 on the nose, seed 000) or &apos;x&apos; (rotor 1 front-right, 45 deg off the nose); rotors count counter-clockwise seen from above, at arm_length from the center" causality="parameter" variability="fixed" initial="exact">
      <String start="+"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="ground_contact" valueReference="79" description="The ground z = 0 holds the vehicle: it rests there level while the net force points down and lifts off when the free vertical acceleration becomes positive; a landing and a takeoff are state events (ME) or are checked after every internal step (CS). Off: nothing stops a fall" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="on_ground" valueReference="80" description="The vehicle rests on the ground (set by a touchdown, cleared by a takeoff)" causality="local" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="contact_indicator" valueReference="81" description="Event indicator of the ground contact: the height z [m] in flight, the free vertical acceleration [m/s2] on the ground; a landing and a takeoff are its sign changes (1 with ground_contact off)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="rotor_1_clockwise" valueReference="82" description="Rotors 1 and 3 spin clockwise seen from above (their drag torque on the body is about +z), rotors 2 and 4 counter-clockwise; false: the other way round" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="38" dependencies="38"/>
      <Unknown index="39" dependencies="39"/>
      <Unknown index="40" dependencies="40"/>
      <Unknown index="41" dependencies="41"/>
      <Unknown index="42" dependencies="42"/>
      <Unknown index="43" dependencies="43"/>
      <Unknown index="44" dependencies="44"/>
      <Unknown index="45" dependencies="45"/>
      <Unknown index="46" dependencies="46"/>
      <Unknown index="47" dependencies="47"/>
      <Unknown index="48" dependencies="48"/>
      <Unknown index="49" dependencies="49"/>
      <Unknown index="50" dependencies="50"/>
      <Unknown index="51" dependencies="51"/>
      <Unknown index="52" dependencies="52"/>
      <Unknown index="53" dependencies="53"/>
      <Unknown index="54" dependencies="54"/>
      <Unknown index="72" dependencies="44 45 46 47"/>
      <Unknown index="73" dependencies="44 45 46 47"/>
      <Unknown index="74" dependencies="44 45 46 47"/>
      <Unknown index="75" dependencies="40 51 52 53 54"/>
      <Unknown index="76" dependencies="29 35 36 37 40 41 42 43 44 45 46 47 51 52 53 54"/>
      <Unknown index="77" dependencies="30 35 36 37 40 41 42 43 44 45 46 47 51 52 53 54"/>
      <Unknown index="78" dependencies="31 35 36 37 40 41 42 43 44 45 46 47 51 52 53 54"/>
    </Outputs>
    <Derivatives>
      <Unknown index="55" dependencies="41"/>
      <Unknown index="56" dependencies="42"/>
      <Unknown index="57" dependencies="43"/>
      <Unknown index="58" dependencies="29 35 36 37 40 41 42 43 44 45 46 47 51 52 53 54"/>
      <Unknown index="59" dependencies="30 35 36 37 40 41 42 43 44 45 46 47 51 52 53 54"/>
      <Unknown index="60" dependencies="31 35 36 37 40 41 42 43 44 45 46 47 51 52 53 54"/>
      <Unknown index="61" dependencies="44 45 46 47 48 49 50"/>
      <Unknown index="62" dependencies="44 45 46 47 48 49 50"/>
      <Unknown index="63" dependencies="44 45 46 47 48 49 50"/>
      <Unknown index="64" dependencies="44 45 46 47 48 49 50"/>
      <Unknown index="65" dependencies="32 40 49 50 51 52 53 54"/>
      <Unknown index="66" dependencies="33 40 48 50 51 52 53 54"/>
      <Unknown index="67" dependencies="34 48 49 51 52 53 54"/>
      <Unknown index="68" dependencies="25 51"/>
      <Unknown index="69" dependencies="26 52"/>
      <Unknown index="70" dependencies="27 53"/>
      <Unknown index="71" dependencies="28 54"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="55" dependencies="3 8 13 14 16 19 35 36 37 40 41 42 43 44 46 47 79 80"/>
      <Unknown index="56" dependencies="3 8 13 14 16 19 35 36 37 40 41 42 43 44 46 47 79 80"/>
      <Unknown index="57" dependencies="3 8 13 14 16 19 35 36 37 40 41 42 43 44 46 47 79 80"/>
      <Unknown index="58" dependencies="3 8 13 14 15 16 17 18 19 20 21 22 23 29 35 36 37 40 41 42 43 44 45 46 47 51 52 53 54 79 80"/>
      <Unknown index="59" dependencies="3 8 13 14 15 16 17 18 19 20 21 22 23 30 35 36 37 40 41 42 43 44 45 46 47 51 52 53 54 79 80"/>
      <Unknown index="60" dependencies="3 8 13 14 15 16 17 18 19 20 21 22 23 31 35 36 37 40 41 42 43 44 45 46 47 51 52 53 54 79 80"/>
      <Unknown index="61" dependencies="3 8 13 14 16 19 24 35 36 37 40 41 42 43 44 45 46 47 48 49 50 79 80"/>
      <Unknown index="62" dependencies="3 8 13 14 16 19 24 35 36 37 40 41 42 43 44 45 46 47 48 49 50 79 80"/>
      <Unknown index="63" dependencies="3 8 13 14 16 19 24 35 36 37 40 41 42 43 44 45 46 47 48 49 50 79 80"/>
      <Unknown index="64" dependencies="3 8 13 14 16 19 24 35 36 37 40 41 42 43 44 45 46 47 48 49 50 79 80"/>
      <Unknown index="65" dependencies="3 4 5 6 7 8 13 14 16 17 18 19 20 21 22 23 32 35 36 37 40 41 42 43 44 46 47 49 50 51 52 53 54 79 80"/>
      <Unknown index="66" dependencies="3 4 5 6 7 8 13 14 16 17 18 19 20 21 22 23 33 35 36 37 40 41 42 43 44 46 47 48 50 51 52 53 54 79 80"/>
      <Unknown index="67" dependencies="3 4 5 6 8 9 13 14 16 19 34 35 36 37 40 41 42 43 44 46 47 48 49 51 52 53 54 79 80 83"/>
      <Unknown index="68" dependencies="10 11 12 25 51 79"/>
      <Unknown index="69" dependencies="10 11 12 26 52 79"/>
      <Unknown index="70" dependencies="10 11 12 27 53 79"/>
      <Unknown index="71" dependencies="10 11 12 28 54 79"/>
      <Unknown index="72" dependencies="40 44 45 46 47 79"/>
      <Unknown index="73" dependencies="40 44 45 46 47 79"/>
      <Unknown index="74" dependencies="40 44 45 46 47 79"/>
      <Unknown index="75" dependencies="8 17 18 19 20 21 22 23 40 51 52 53 54 79"/>
      <Unknown index="76" dependencies="3 8 13 14 15 16 17 18 19 20 21 22 23 29 35 36 37 40 41 42 43 44 45 46 47 51 52 53 54 79 80"/>
      <Unknown index="77" dependencies="3 8 13 14 15 16 17 18 19 20 21 22 23 30 35 36 37 40 41 42 43 44 45 46 47 51 52 53 54 79 80"/>
      <Unknown index="78" dependencies="3 8 13 14 15 16 17 18 19 20 21 22 23 31 35 36 37 40 41 42 43 44 45 46 47 51 52 53 54 79 80"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
