<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="TiltingQuadrotor" instantiationToken="{93c39e5b-49cf-90ef-1d61-4a6ce37e6a76}" description="Seed 003&apos;s tilting (fully actuated) quadrotor: rigid body, four rotors each tilting about its arm, motor lag, tilt servos with lag, rate limit and bounds, translational and rotational drag, external wrench" generationTool="quadfmu 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="TiltingQuadrotor" needsCompletedIntegratorStep="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true"/>
  <CoSimulation modelIdentifier="TiltingQuadrotor" canHandleVariableCommunicationStepSize="true" hasEventMode="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true"/>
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
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="internal_step" valueReference="1" description="Co-Simulation: fixed step of the internal RK4 solver (ignored in Model Exchange, and by sampled models, which step at their sample period)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" max="0.1" start="0.001"/>
    <Float64 name="mass" valueReference="2" description="Vehicle mass (the Iris&apos;s: seed 003 gives none)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="0.001" max="1000.0" start="1.5"/>
    <Float64 name="Ixx" valueReference="3" description="Moment of inertia about body x (the Iris&apos;s)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-9" max="1000.0" start="0.029125"/>
    <Float64 name="Iyy" valueReference="4" description="Moment of inertia about body y (the Iris&apos;s)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-9" max="1000.0" start="0.029125"/>
    <Float64 name="Izz" valueReference="5" description="Moment of inertia about body z (the Iris&apos;s)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-9" max="1000.0" start="0.055225"/>
    <Float64 name="arm_length" valueReference="6" description="Distance l from the center to each rotor (the Iris&apos;s)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10.0" start="0.255"/>
    <Float64 name="k_f" valueReference="7" description="Rotor thrust coefficient c_f, f_i = k_f w_i^2 along the rotor&apos;s tilted axis" causality="parameter" variability="fixed" initial="exact" unit="N.s2/rad2" min="1e-12" max="1.0" start="5.84e-6"/>
    <Float64 name="k_m" valueReference="8" description="Rotor drag-torque coefficient c_m, k_m w_i^2 along the rotor&apos;s tilted axis" causality="parameter" variability="fixed" initial="exact" unit="N.m.s2/rad2" min="0.0" max="1.0" start="3.5039999999999996e-7"/>
    <Float64 name="tau_motor" valueReference="9" description="Motor time constant of the first-order speed lag" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0001" max="10.0" start="0.0125"/>
    <Float64 name="w_min" valueReference="10" description="Minimum rotor speed" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.0" max="100000.0" start="0.0"/>
    <Float64 name="w_max" valueReference="11" description="Maximum rotor speed; must exceed w_min" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.0" max="100000.0" start="1100.0"/>
    <Float64 name="tau_servo" valueReference="12" description="Tilt servo time constant of the first-order lag (assumed: a fast hobby servo)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0001" max="10.0" start="0.03"/>
    <Float64 name="tilt_rate_max" valueReference="13" description="Tilt servo rate limit (assumed: 0.1 s per 60 deg)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.001" max="10000.0" start="10.0"/>
    <Float64 name="tilt_max" valueReference="14" description="Tilt bound: each tilt command is clamped to [-tilt_max, tilt_max] (45 deg)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="0.0" max="1.5" start="0.7853981633974483"/>
    <Float64 name="drag_x" valueReference="15" description="Translational drag A_T along body x, on the body-frame velocity" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000.0" start="0.25"/>
    <Float64 name="drag_y" valueReference="16" description="Translational drag A_T along body y" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000.0" start="0.25"/>
    <Float64 name="drag_z" valueReference="17" description="Translational drag A_T along body z" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000.0" start="0.3"/>
    <Float64 name="rot_drag_x" valueReference="18" description="Rotational drag A_R about body x (assumed)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s" min="0.0" max="1000.0" start="0.002"/>
    <Float64 name="rot_drag_y" valueReference="19" description="Rotational drag A_R about body y (assumed)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s" min="0.0" max="1000.0" start="0.002"/>
    <Float64 name="rot_drag_z" valueReference="20" description="Rotational drag A_R about body z (assumed)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s" min="0.0" max="1000.0" start="0.002"/>
    <Float64 name="g" valueReference="21" description="Gravitational acceleration (standard gravity)" causality="parameter" variability="fixed" initial="exact" unit="m/s2" min="0.0" max="100.0" start="9.80665"/>
    <Float64 name="k_norm" valueReference="22" description="Gain of the quaternion norm stabilization k_norm (1 - |q|^2) q" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.0" max="1000.0" start="1.0"/>
    <Boolean name="rotor_1_clockwise" valueReference="23" description="Rotors 1 and 2 spin clockwise seen from above (their drag torque on the body along +their axis), rotors 3 and 4 counter-clockwise; false: the other way round" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="rotor_speed_cmd_1" valueReference="24" description="Speed command of rotor 1: right arm (0, -l, 0) body FLU, tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins clockwise seen from above unless rotor_1_clockwise is false; clamped to [w_min, w_max]" causality="input" variability="continuous" unit="rad/s" start="793.5413246354027"/>
    <Float64 name="rotor_speed_cmd_2" valueReference="25" description="Speed command of rotor 2: left arm (0, +l, 0), tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins as rotor 1; clamped to [w_min, w_max]" causality="input" variability="continuous" unit="rad/s" start="793.5413246354027"/>
    <Float64 name="rotor_speed_cmd_3" valueReference="26" description="Speed command of rotor 3: front arm (+l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins against rotor 1; clamped to [w_min, w_max]" causality="input" variability="continuous" unit="rad/s" start="793.5413246354027"/>
    <Float64 name="rotor_speed_cmd_4" valueReference="27" description="Speed command of rotor 4: back arm (-l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins as rotor 3; clamped to [w_min, w_max]" causality="input" variability="continuous" unit="rad/s" start="793.5413246354027"/>
    <Float64 name="tilt_cmd_1" valueReference="28" description="Tilt command of rotor 1: right arm (0, -l, 0) body FLU, tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins clockwise seen from above unless rotor_1_clockwise is false; clamped to [-tilt_max, tilt_max]" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="tilt_cmd_2" valueReference="29" description="Tilt command of rotor 2: left arm (0, +l, 0), tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins as rotor 1; clamped to [-tilt_max, tilt_max]" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="tilt_cmd_3" valueReference="30" description="Tilt command of rotor 3: front arm (+l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins against rotor 1; clamped to [-tilt_max, tilt_max]" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="tilt_cmd_4" valueReference="31" description="Tilt command of rotor 4: back arm (-l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins as rotor 3; clamped to [-tilt_max, tilt_max]" causality="input" variability="continuous" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="force_ext_x" valueReference="32" description="External force on the vehicle, world x (east)" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="force_ext_y" valueReference="33" description="External force on the vehicle, world y (north)" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="force_ext_z" valueReference="34" description="External force on the vehicle, world z (up)" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="torque_ext_x" valueReference="35" description="External torque, body x (forward)" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="torque_ext_y" valueReference="36" description="External torque, body y (left)" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="torque_ext_z" valueReference="37" description="External torque, body z (up)" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="x" valueReference="38" description="Vehicle position, world ENU x (east)" causality="output" variability="continuous" initial="exact" unit="m" start="0.0"/>
    <Float64 name="y" valueReference="39" description="Vehicle position, world ENU y (north)" causality="output" variability="continuous" initial="exact" unit="m" start="0.0"/>
    <Float64 name="z" valueReference="40" description="Vehicle position, world ENU z (up)" causality="output" variability="continuous" initial="exact" unit="m" start="1.5"/>
    <Float64 name="vx" valueReference="41" description="Vehicle velocity, world ENU x" causality="output" variability="continuous" initial="exact" unit="m/s" start="0.0"/>
    <Float64 name="vy" valueReference="42" description="Vehicle velocity, world ENU y" causality="output" variability="continuous" initial="exact" unit="m/s" start="0.0"/>
    <Float64 name="vz" valueReference="43" description="Vehicle velocity, world ENU z" causality="output" variability="continuous" initial="exact" unit="m/s" start="0.0"/>
    <Float64 name="qw" valueReference="44" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component w" causality="output" variability="continuous" initial="exact" unit="1" start="1.0"/>
    <Float64 name="qx" valueReference="45" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component x" causality="output" variability="continuous" initial="exact" unit="1" start="0.0"/>
    <Float64 name="qy" valueReference="46" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component y" causality="output" variability="continuous" initial="exact" unit="1" start="0.0"/>
    <Float64 name="qz" valueReference="47" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component z" causality="output" variability="continuous" initial="exact" unit="1" start="0.0"/>
    <Float64 name="p" valueReference="48" description="Angular rate about body FLU x (forward, roll rate), in the body frame" causality="output" variability="continuous" initial="exact" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="q" valueReference="49" description="Angular rate about body FLU y (left, pitch rate), in the body frame" causality="output" variability="continuous" initial="exact" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="r" valueReference="50" description="Angular rate about body FLU z (up, yaw rate), in the body frame" causality="output" variability="continuous" initial="exact" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    <Float64 name="rotor_speed_1" valueReference="51" description="Speed of rotor 1: right arm (0, -l, 0) body FLU, tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins clockwise seen from above unless rotor_1_clockwise is false" causality="output" variability="continuous" initial="exact" unit="rad/s" nominal="1000.0" start="793.5413246354027"/>
    <Float64 name="rotor_speed_2" valueReference="52" description="Speed of rotor 2: left arm (0, +l, 0), tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins as rotor 1" causality="output" variability="continuous" initial="exact" unit="rad/s" nominal="1000.0" start="793.5413246354027"/>
    <Float64 name="rotor_speed_3" valueReference="53" description="Speed of rotor 3: front arm (+l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins against rotor 1" causality="output" variability="continuous" initial="exact" unit="rad/s" nominal="1000.0" start="793.5413246354027"/>
    <Float64 name="rotor_speed_4" valueReference="54" description="Speed of rotor 4: back arm (-l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins as rotor 3" causality="output" variability="continuous" initial="exact" unit="rad/s" nominal="1000.0" start="793.5413246354027"/>
    <Float64 name="tilt_1" valueReference="55" description="Tilt angle of rotor 1: right arm (0, -l, 0) body FLU, tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins clockwise seen from above unless rotor_1_clockwise is false" causality="output" variability="continuous" initial="exact" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="tilt_2" valueReference="56" description="Tilt angle of rotor 2: left arm (0, +l, 0), tilts about body y (alpha &gt; 0 leans its thrust toward +x), spins as rotor 1" causality="output" variability="continuous" initial="exact" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="tilt_3" valueReference="57" description="Tilt angle of rotor 3: front arm (+l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins against rotor 1" causality="output" variability="continuous" initial="exact" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="tilt_4" valueReference="58" description="Tilt angle of rotor 4: back arm (-l, 0, 0), tilts about body x (alpha &gt; 0 leans its thrust toward -y), spins as rotor 3" causality="output" variability="continuous" initial="exact" unit="rad" displayUnit="deg" start="0.0"/>
    <Float64 name="der(x)" valueReference="59" description="Time derivative of x" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="38"/>
    <Float64 name="der(y)" valueReference="60" description="Time derivative of y" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="39"/>
    <Float64 name="der(z)" valueReference="61" description="Time derivative of z" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="40"/>
    <Float64 name="der(vx)" valueReference="62" description="Time derivative of vx" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="41"/>
    <Float64 name="der(vy)" valueReference="63" description="Time derivative of vy" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="42"/>
    <Float64 name="der(vz)" valueReference="64" description="Time derivative of vz" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="43"/>
    <Float64 name="der(qw)" valueReference="65" description="Time derivative of qw" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="44"/>
    <Float64 name="der(qx)" valueReference="66" description="Time derivative of qx" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="45"/>
    <Float64 name="der(qy)" valueReference="67" description="Time derivative of qy" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="46"/>
    <Float64 name="der(qz)" valueReference="68" description="Time derivative of qz" causality="local" variability="continuous" initial="calculated" unit="1/s" derivative="47"/>
    <Float64 name="der(p)" valueReference="69" description="Time derivative of p" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="48"/>
    <Float64 name="der(q)" valueReference="70" description="Time derivative of q" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="49"/>
    <Float64 name="der(r)" valueReference="71" description="Time derivative of r" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="50"/>
    <Float64 name="der(rotor_speed_1)" valueReference="72" description="Time derivative of rotor_speed_1" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="51"/>
    <Float64 name="der(rotor_speed_2)" valueReference="73" description="Time derivative of rotor_speed_2" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="52"/>
    <Float64 name="der(rotor_speed_3)" valueReference="74" description="Time derivative of rotor_speed_3" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="53"/>
    <Float64 name="der(rotor_speed_4)" valueReference="75" description="Time derivative of rotor_speed_4" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="54"/>
    <Float64 name="der(tilt_1)" valueReference="76" description="Time derivative of tilt_1" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="55"/>
    <Float64 name="der(tilt_2)" valueReference="77" description="Time derivative of tilt_2" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="56"/>
    <Float64 name="der(tilt_3)" valueReference="78" description="Time derivative of tilt_3" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="57"/>
    <Float64 name="der(tilt_4)" valueReference="79" description="Time derivative of tilt_4" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="58"/>
    <Float64 name="roll" valueReference="80" description="Roll angle phi (ZYX Euler)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pitch" valueReference="81" description="Pitch angle theta (ZYX Euler)" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="yaw" valueReference="82" description="Yaw angle psi (ZYX Euler), in (-pi, pi]" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="force_x" valueReference="83" description="Rotor force, body x" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="force_y" valueReference="84" description="Rotor force, body y" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="force_z" valueReference="85" description="Rotor force, body z" causality="output" variability="continuous" initial="calculated" unit="N"/>
  </ModelVariables>
  <ModelStructure>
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
    <Output valueReference="54" dependencies="54"/>
    <Output valueReference="55" dependencies="55"/>
    <Output valueReference="56" dependencies="56"/>
    <Output valueReference="57" dependencies="57"/>
    <Output valueReference="58" dependencies="58"/>
    <Output valueReference="80" dependencies="44 45 46 47"/>
    <Output valueReference="81" dependencies="44 45 46 47"/>
    <Output valueReference="82" dependencies="44 45 46 47"/>
    <Output valueReference="83" dependencies="51 52 55 56"/>
    <Output valueReference="84" dependencies="53 54 57 58"/>
    <Output valueReference="85" dependencies="51 52 53 54 55 56 57 58"/>
    <ContinuousStateDerivative valueReference="59" dependencies="41"/>
    <ContinuousStateDerivative valueReference="60" dependencies="42"/>
    <ContinuousStateDerivative valueReference="61" dependencies="43"/>
    <ContinuousStateDerivative valueReference="62" dependencies="32 41 42 43 44 45 46 47 51 52 53 54 55 56 57 58"/>
    <ContinuousStateDerivative valueReference="63" dependencies="33 41 42 43 44 45 46 47 51 52 53 54 55 56 57 58"/>
    <ContinuousStateDerivative valueReference="64" dependencies="34 41 42 43 44 45 46 47 51 52 53 54 55 56 57 58"/>
    <ContinuousStateDerivative valueReference="65" dependencies="44 45 46 47 48 49 50"/>
    <ContinuousStateDerivative valueReference="66" dependencies="44 45 46 47 48 49 50"/>
    <ContinuousStateDerivative valueReference="67" dependencies="44 45 46 47 48 49 50"/>
    <ContinuousStateDerivative valueReference="68" dependencies="44 45 46 47 48 49 50"/>
    <ContinuousStateDerivative valueReference="69" dependencies="35 48 49 50 51 52 55 56"/>
    <ContinuousStateDerivative valueReference="70" dependencies="36 48 49 50 53 54 57 58"/>
    <ContinuousStateDerivative valueReference="71" dependencies="37 48 49 50 51 52 53 54 55 56 57 58"/>
    <ContinuousStateDerivative valueReference="72" dependencies="24 51"/>
    <ContinuousStateDerivative valueReference="73" dependencies="25 52"/>
    <ContinuousStateDerivative valueReference="74" dependencies="26 53"/>
    <ContinuousStateDerivative valueReference="75" dependencies="27 54"/>
    <ContinuousStateDerivative valueReference="76" dependencies="28 55"/>
    <ContinuousStateDerivative valueReference="77" dependencies="29 56"/>
    <ContinuousStateDerivative valueReference="78" dependencies="30 57"/>
    <ContinuousStateDerivative valueReference="79" dependencies="31 58"/>
    <InitialUnknown valueReference="59" dependencies="41"/>
    <InitialUnknown valueReference="60" dependencies="42"/>
    <InitialUnknown valueReference="61" dependencies="43"/>
    <InitialUnknown valueReference="62" dependencies="2 7 15 16 17 32 41 42 43 44 45 46 47 51 52 53 54 55 56 57 58"/>
    <InitialUnknown valueReference="63" dependencies="2 7 15 16 17 33 41 42 43 44 45 46 47 51 52 53 54 55 56 57 58"/>
    <InitialUnknown valueReference="64" dependencies="2 7 15 16 17 21 34 41 42 43 44 45 46 47 51 52 53 54 55 56 57 58"/>
    <InitialUnknown valueReference="65" dependencies="22 44 45 46 47 48 49 50"/>
    <InitialUnknown valueReference="66" dependencies="22 44 45 46 47 48 49 50"/>
    <InitialUnknown valueReference="67" dependencies="22 44 45 46 47 48 49 50"/>
    <InitialUnknown valueReference="68" dependencies="22 44 45 46 47 48 49 50"/>
    <InitialUnknown valueReference="69" dependencies="3 4 5 6 7 8 18 23 35 48 49 50 51 52 55 56"/>
    <InitialUnknown valueReference="70" dependencies="3 4 5 6 7 8 19 23 36 48 49 50 53 54 57 58"/>
    <InitialUnknown valueReference="71" dependencies="3 4 5 6 7 8 20 23 37 48 49 50 51 52 53 54 55 56 57 58"/>
    <InitialUnknown valueReference="72" dependencies="9 10 11 24 51"/>
    <InitialUnknown valueReference="73" dependencies="9 10 11 25 52"/>
    <InitialUnknown valueReference="74" dependencies="9 10 11 26 53"/>
    <InitialUnknown valueReference="75" dependencies="9 10 11 27 54"/>
    <InitialUnknown valueReference="76" dependencies="12 13 14 28 55"/>
    <InitialUnknown valueReference="77" dependencies="12 13 14 29 56"/>
    <InitialUnknown valueReference="78" dependencies="12 13 14 30 57"/>
    <InitialUnknown valueReference="79" dependencies="12 13 14 31 58"/>
    <InitialUnknown valueReference="80" dependencies="44 45 46 47"/>
    <InitialUnknown valueReference="81" dependencies="44 45 46 47"/>
    <InitialUnknown valueReference="82" dependencies="44 45 46 47"/>
    <InitialUnknown valueReference="83" dependencies="7 51 52 55 56"/>
    <InitialUnknown valueReference="84" dependencies="7 53 54 57 58"/>
    <InitialUnknown valueReference="85" dependencies="7 51 52 53 54 55 56 57 58"/>
  </ModelStructure>
</fmiModelDescription>
