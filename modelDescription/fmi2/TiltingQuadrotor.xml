<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TiltingQuadrotor" guid="{93c39e5b-49cf-90ef-1d61-4a6ce37e6a76}" description="Seed 003&apos;s tilting (fully actuated) quadrotor: rigid body, four rotors each tilting about its arm, motor lag, tilt servos with lag, rate limit and bounds, translational and rotational drag, external wrench" generationTool="quadfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="TiltingQuadrotor" completedIntegratorStepNotNeeded="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="TiltingQuadrotor" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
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
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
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
    <ScalarVariable name="mass" valueReference="2" description="Vehicle mass (the Iris&apos;s: seed 003 gives none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="Ixx" valueReference="3" description="Moment of inertia about body x (the Iris&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000.0" start="0.029125"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="Iyy" valueReference="4" description="Moment of inertia about body y (the Iris&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000.0" start="0.029125"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="Izz" valueReference="5" description="Moment of inertia about body z (the Iris&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000.0" start="0.055225"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="arm_length" valueReference="6" description="Distance l from the center to each rotor (the Iris&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10.0" start="0.255"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="k_f" valueReference="7" description="Rotor thrust coefficient c_f, f_i = k_f w_i^2 along the rotor&apos;s tilted axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/rad2" min="1e-12" max="1.0" start="5.84e-6"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="k_m" valueReference="8" description="Rotor drag-torque coefficient c_m, k_m w_i^2 along the rotor&apos;s tilted axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2/rad2" min="0.0" max="1.0" start="3.5039999999999996e-7"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="tau_motor" valueReference="9" description="Motor time constant of the first-order speed lag" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="10.0" start="0.0125"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="w_min" valueReference="10" description="Minimum rotor speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="w_max" valueReference="11" description="Maximum rotor speed; must exceed w_min" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" max="100000.0" start="1100.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="tau_servo" valueReference="12" description="Tilt servo time constant of the first-order lag (assumed: a fast hobby servo)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="10.0" start="0.03"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="tilt_rate_max" valueReference="13" description="Tilt servo rate limit (assumed: 0.1 s per 60 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.001" max="10000.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="tilt_max" valueReference="14" description="Tilt bound: each tilt command is clamped to [-tilt_max, tilt_max] (45 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1.5" start="0.7853981633974483"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="drag_x" valueReference="15" description="Translational drag A_T along body x, on the body-frame velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000.0" start="0.25"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="drag_y" valueReference="16" description="Translational drag A_T along body y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000.0" start="0.25"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="drag_z" valueReference="17" description="Translational drag A_T along body z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="rot_drag_x" valueReference="18" description="Rotational drag A_R about body x (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" min="0.0" max="1000.0" start="0.002"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="rot_drag_y" valueReference="19" description="Rotational drag A_R about body y (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" min="0.0" max="1000.0" start="0.002"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="rot_drag_z" valueReference="20" description="Rotational drag A_R about body z (assumed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" min="0.0" max="1000.0" start="0.002"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="g" valueReference="21" description="Gravitational acceleration (standard gravity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" max="100.0" start="9.80665"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="k_norm" valueReference="22" description="Gain of the quaternion norm stabilization k_norm (1 - |q|^2) q" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="rotor_1_clockwise" valueReference="23" description="Rotors 1 and 2 spin clockwise seen from above (their drag torque on the body along +their axis), rotors 3 and 4 counter-clockwise; false: the other way round" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="rotor_speed_cmd_1" valueReference="24" description="Speed command of rotor 1: right arm (0, -l, 0) body FLU, tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins clockwise seen from above unless rotor_1_clockwise is false; clamped to [w_min, w_max]" causality="input" variability="continuous">
      <Real unit="rad/s" start="793.5413246354027"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="rotor_speed_cmd_2" valueReference="25" description="Speed command of rotor 2: left arm (0, +l, 0), tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins as rotor 1; clamped to [w_min, w_max]" causality="input" variability="continuous">
      <Real unit="rad/s" start="793.5413246354027"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="rotor_speed_cmd_3" valueReference="26" description="Speed command of rotor 3: front arm (+l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins against rotor 1; clamped to [w_min, w_max]" causality="input" variability="continuous">
      <Real unit="rad/s" start="793.5413246354027"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="rotor_speed_cmd_4" valueReference="27" description="Speed command of rotor 4: back arm (-l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins as rotor 3; clamped to [w_min, w_max]" causality="input" variability="continuous">
      <Real unit="rad/s" start="793.5413246354027"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="tilt_cmd_1" valueReference="28" description="Tilt command of rotor 1: right arm (0, -l, 0) body FLU, tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins clockwise seen from above unless rotor_1_clockwise is false; clamped to [-tilt_max, tilt_max]" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="tilt_cmd_2" valueReference="29" description="Tilt command of rotor 2: left arm (0, +l, 0), tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins as rotor 1; clamped to [-tilt_max, tilt_max]" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="tilt_cmd_3" valueReference="30" description="Tilt command of rotor 3: front arm (+l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins against rotor 1; clamped to [-tilt_max, tilt_max]" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="tilt_cmd_4" valueReference="31" description="Tilt command of rotor 4: back arm (-l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins as rotor 3; clamped to [-tilt_max, tilt_max]" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="force_ext_x" valueReference="32" description="External force on the vehicle, world x (east)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="force_ext_y" valueReference="33" description="External force on the vehicle, world y (north)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="force_ext_z" valueReference="34" description="External force on the vehicle, world z (up)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="torque_ext_x" valueReference="35" description="External torque, body x (forward)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="torque_ext_y" valueReference="36" description="External torque, body y (left)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="torque_ext_z" valueReference="37" description="External torque, body z (up)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="x" valueReference="38" description="Vehicle position, world ENU x (east)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="y" valueReference="39" description="Vehicle position, world ENU y (north)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="z" valueReference="40" description="Vehicle position, world ENU z (up)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="vx" valueReference="41" description="Vehicle velocity, world ENU x" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="vy" valueReference="42" description="Vehicle velocity, world ENU y" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="vz" valueReference="43" description="Vehicle velocity, world ENU z" causality="output" variability="continuous" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="qw" valueReference="44" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component w" causality="output" variability="continuous" initial="exact">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="qx" valueReference="45" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component x" causality="output" variability="continuous" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="qy" valueReference="46" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component y" causality="output" variability="continuous" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="qz" valueReference="47" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component z" causality="output" variability="continuous" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="p" valueReference="48" description="Angular rate about body FLU x (forward, roll rate), in the body frame" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="q" valueReference="49" description="Angular rate about body FLU y (left, pitch rate), in the body frame" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="r" valueReference="50" description="Angular rate about body FLU z (up, yaw rate), in the body frame" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="rotor_speed_1" valueReference="51" description="Speed of rotor 1: right arm (0, -l, 0) body FLU, tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins clockwise seen from above unless rotor_1_clockwise is false" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" nominal="1000.0" start="793.5413246354027"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="rotor_speed_2" valueReference="52" description="Speed of rotor 2: left arm (0, +l, 0), tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins as rotor 1" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" nominal="1000.0" start="793.5413246354027"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="rotor_speed_3" valueReference="53" description="Speed of rotor 3: front arm (+l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins against rotor 1" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" nominal="1000.0" start="793.5413246354027"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="rotor_speed_4" valueReference="54" description="Speed of rotor 4: back arm (-l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins as rotor 3" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" nominal="1000.0" start="793.5413246354027"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="tilt_1" valueReference="55" description="Tilt angle of rotor 1: right arm (0, -l, 0) body FLU, tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins clockwise seen from above unless rotor_1_clockwise is false" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="tilt_2" valueReference="56" description="Tilt angle of rotor 2: left arm (0, +l, 0), tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins as rotor 1" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="tilt_3" valueReference="57" description="Tilt angle of rotor 3: front arm (+l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins against rotor 1" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="tilt_4" valueReference="58" description="Tilt angle of rotor 4: back arm (-l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins as rotor 3" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="der(x)" valueReference="59" description="Time derivative of x" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="39"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="der(y)" valueReference="60" description="Time derivative of y" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="40"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="der(z)" valueReference="61" description="Time derivative of z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="41"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="der(vx)" valueReference="62" description="Time derivative of vx" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="42"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="der(vy)" valueReference="63" description="Time derivative of vy" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="43"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="der(vz)" valueReference="64" description="Time derivative of vz" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="44"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="der(qw)" valueReference="65" description="Time derivative of qw" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="45"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="der(qx)" valueReference="66" description="Time derivative of qx" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="46"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="der(qy)" valueReference="67" description="Time derivative of qy" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="47"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="der(qz)" valueReference="68" description="Time derivative of qz" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" derivative="48"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="der(p)" valueReference="69" description="Time derivative of p" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="49"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="der(q)" valueReference="70" description="Time derivative of q" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="50"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="der(r)" valueReference="71" description="Time derivative of r" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="51"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="der(rotor_speed_1)" valueReference="72" description="Time derivative of rotor_speed_1" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="52"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="der(rotor_speed_2)" valueReference="73" description="Time derivative of rotor_speed_2" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="53"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="der(rotor_speed_3)" valueReference="74" description="Time derivative of rotor_speed_3" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="54"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="der(rotor_speed_4)" valueReference="75" description="Time derivative of rotor_speed_4" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="55"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="der(tilt_1)" valueReference="76" description="Time derivative of tilt_1" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="56"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="der(tilt_2)" valueReference="77" description="Time derivative of tilt_2" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="57"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="der(tilt_3)" valueReference="78" description="Time derivative of tilt_3" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="58"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="der(tilt_4)" valueReference="79" description="Time derivative of tilt_4" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="59"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="roll" valueReference="80" description="Roll angle phi (ZYX Euler)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="pitch" valueReference="81" description="Pitch angle theta (ZYX Euler)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="yaw" valueReference="82" description="Yaw angle psi (ZYX Euler), in (-pi, pi]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="force_x" valueReference="83" description="Rotor force, body x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="force_y" valueReference="84" description="Rotor force, body y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="force_z" valueReference="85" description="Rotor force, body z" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="55" dependencies="55"/>
      <Unknown index="56" dependencies="56"/>
      <Unknown index="57" dependencies="57"/>
      <Unknown index="58" dependencies="58"/>
      <Unknown index="59" dependencies="59"/>
      <Unknown index="81" dependencies="45 46 47 48"/>
      <Unknown index="82" dependencies="45 46 47 48"/>
      <Unknown index="83" dependencies="45 46 47 48"/>
      <Unknown index="84" dependencies="52 53 56 57"/>
      <Unknown index="85" dependencies="54 55 58 59"/>
      <Unknown index="86" dependencies="52 53 54 55 56 57 58 59"/>
    </Outputs>
    <Derivatives>
      <Unknown index="60" dependencies="42"/>
      <Unknown index="61" dependencies="43"/>
      <Unknown index="62" dependencies="44"/>
      <Unknown index="63" dependencies="33 42 43 44 45 46 47 48 52 53 54 55 56 57 58 59"/>
      <Unknown index="64" dependencies="34 42 43 44 45 46 47 48 52 53 54 55 56 57 58 59"/>
      <Unknown index="65" dependencies="35 42 43 44 45 46 47 48 52 53 54 55 56 57 58 59"/>
      <Unknown index="66" dependencies="45 46 47 48 49 50 51"/>
      <Unknown index="67" dependencies="45 46 47 48 49 50 51"/>
      <Unknown index="68" dependencies="45 46 47 48 49 50 51"/>
      <Unknown index="69" dependencies="45 46 47 48 49 50 51"/>
      <Unknown index="70" dependencies="36 49 50 51 52 53 56 57"/>
      <Unknown index="71" dependencies="37 49 50 51 54 55 58 59"/>
      <Unknown index="72" dependencies="38 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="73" dependencies="25 52"/>
      <Unknown index="74" dependencies="26 53"/>
      <Unknown index="75" dependencies="27 54"/>
      <Unknown index="76" dependencies="28 55"/>
      <Unknown index="77" dependencies="29 56"/>
      <Unknown index="78" dependencies="30 57"/>
      <Unknown index="79" dependencies="31 58"/>
      <Unknown index="80" dependencies="32 59"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="60" dependencies="42"/>
      <Unknown index="61" dependencies="43"/>
      <Unknown index="62" dependencies="44"/>
      <Unknown index="63" dependencies="3 8 16 17 18 33 42 43 44 45 46 47 48 52 53 54 55 56 57 58 59"/>
      <Unknown index="64" dependencies="3 8 16 17 18 34 42 43 44 45 46 47 48 52 53 54 55 56 57 58 59"/>
      <Unknown index="65" dependencies="3 8 16 17 18 22 35 42 43 44 45 46 47 48 52 53 54 55 56 57 58 59"/>
      <Unknown index="66" dependencies="23 45 46 47 48 49 50 51"/>
      <Unknown index="67" dependencies="23 45 46 47 48 49 50 51"/>
      <Unknown index="68" dependencies="23 45 46 47 48 49 50 51"/>
      <Unknown index="69" dependencies="23 45 46 47 48 49 50 51"/>
      <Unknown index="70" dependencies="4 5 6 7 8 9 19 24 36 49 50 51 52 53 56 57"/>
      <Unknown index="71" dependencies="4 5 6 7 8 9 20 24 37 49 50 51 54 55 58 59"/>
      <Unknown index="72" dependencies="4 5 6 7 8 9 21 24 38 49 50 51 52 53 54 55 56 57 58 59"/>
      <Unknown index="73" dependencies="10 11 12 25 52"/>
      <Unknown index="74" dependencies="10 11 12 26 53"/>
      <Unknown index="75" dependencies="10 11 12 27 54"/>
      <Unknown index="76" dependencies="10 11 12 28 55"/>
      <Unknown index="77" dependencies="13 14 15 29 56"/>
      <Unknown index="78" dependencies="13 14 15 30 57"/>
      <Unknown index="79" dependencies="13 14 15 31 58"/>
      <Unknown index="80" dependencies="13 14 15 32 59"/>
      <Unknown index="81" dependencies="45 46 47 48"/>
      <Unknown index="82" dependencies="45 46 47 48"/>
      <Unknown index="83" dependencies="45 46 47 48"/>
      <Unknown index="84" dependencies="8 52 53 56 57"/>
      <Unknown index="85" dependencies="8 54 55 58 59"/>
      <Unknown index="86" dependencies="8 52 53 54 55 56 57 58 59"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
