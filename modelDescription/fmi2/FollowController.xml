<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FollowController" guid="{d8f62a93-a9da-c30f-09a9-9773d5adc80c}" description="Avoidance-augmented cascaded controller: setpoint behind the person, repulsive + vortex field with blending, hysteresis, smoothing, saturation; altitude PID, position PD, attitude PD, yaw PD, priority mixer" generationTool="quadfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="1">
  <ModelExchange modelIdentifier="FollowController" completedIntegratorStepNotNeeded="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="FollowController" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-6" stepSize="0.002"/>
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
    <ScalarVariable name="follow_dist" valueReference="2" description="Follow distance behind the person (seed 000: 1.2 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="1.2"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="lateral_offset" valueReference="3" description="Lateral offset of the setpoint, to the person&apos;s left" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="altitude" valueReference="4" description="Desired altitude above the person&apos;s ground (seed 000: 1.5 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="kp_z" valueReference="5" description="Altitude P gain [m/s^2 per m]: with kd_z a 3 rad/s, 0.9-damped vertical loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" max="10000.0" start="9.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="ki_z" valueReference="6" description="Altitude I gain [m/s^2 per m s]: removes the hover thrust error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s3" min="0.0" max="10000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="kd_z" valueReference="7" description="Altitude D gain [m/s^2 per m/s] on the vertical velocity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="10000.0" start="5.4"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="integral_limit" valueReference="8" description="Anti-windup: bound of the altitude integral" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m.s" min="0.0" max="10000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="kp_xy" valueReference="9" description="Horizontal P gain: a 1.5 rad/s outer loop, well below the attitude loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" max="10000.0" start="2.25"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="kd_xy" valueReference="10" description="Horizontal D gain on the velocity error (0.9 damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="10000.0" start="2.7"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="max_tilt" valueReference="11" description="Tilt limit of the desired roll and pitch (20 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" max="1.2" start="0.35"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="error_max" valueReference="12" description="Bound of the horizontal position error before the avoidance force is added (lets the field outweigh a distant setpoint)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="kp_att" valueReference="13" description="Roll/pitch P gain [rad/s^2 per rad]: a 12 rad/s inner loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" max="1000000.0" start="150.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="kd_att" valueReference="14" description="Roll/pitch D gain on the body rate (0.8 damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="100000.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="kp_yaw" valueReference="15" description="Yaw P gain on the wrapped heading error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="0.0" max="1000000.0" start="9.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="kd_yaw" valueReference="16" description="Yaw D gain on the yaw rate error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.0" max="100000.0" start="6.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="k_rep" valueReference="17" description="Repulsive gain k_rep: reference shift at full strength (seed 000: 0.7 in CoppeliaSim units)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="k_vor" valueReference="18" description="Vortex gain k_vor: tangential reference shift at full strength (seed 000: 0.7)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="d_influence" valueReference="19" description="Influence radius d0 of the field, from the vehicle center" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1000.0" start="2.5"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="d_full" valueReference="20" description="Distance at which sigma(d) reaches 1 (full strength)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="d_on" valueReference="21" description="Avoidance turns on when d_min falls below d_on (seed 000: 0.3 in its units)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="d_off" valueReference="22" description="Avoidance turns off when d_min exceeds d_off; must exceed d_on (seed 000: 1.0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000.0" start="2.2"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="d_soft" valueReference="23" description="Blending buffer d_soft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="smoothing_factor" valueReference="24" description="Force smoothing a in F_k = (1 - a) F_k-1 + a F_raw at the sample period (time constant period / a = 0.1 s; the seed&apos;s 0.4 at its 50 ms step is 0.125 s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-6" max="1.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="sample_period" valueReference="25" description="Controller sample period: Co-Simulation samples the inputs and steps the states every period" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-5" max="1.0" start="0.002"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="f_max" valueReference="26" description="Saturation F_max of the avoidance reference shift" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000.0" start="2.5"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="mass" valueReference="27" description="Vehicle mass (Quadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1000.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="g" valueReference="28" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.0" max="100.0" start="9.80665"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="Ixx" valueReference="29" description="Inertia about body x (Quadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000.0" start="0.029125"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="Iyy" valueReference="30" description="Inertia about body y (Quadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000.0" start="0.029125"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="Izz" valueReference="31" description="Inertia about body z (Quadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-9" max="1000.0" start="0.055225"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="arm_length" valueReference="32" description="Arm length l of the &apos;+&apos; mixer (Quadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10.0" start="0.255"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="k_f" valueReference="33" description="Rotor thrust coefficient (Quadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/rad2" min="1e-12" max="1.0" start="5.84e-6"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="k_m" valueReference="34" description="Rotor drag-torque coefficient (Quadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2/rad2" min="0.0" max="1.0" start="3.5039999999999996e-7"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="w_min" valueReference="35" description="Minimum rotor speed command (Quadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="w_max" valueReference="36" description="Maximum rotor speed command (Quadrotor default)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" max="100000.0" start="1100.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="avoidance_enabled" valueReference="37" description="Apply the repulsive + vortex field at all" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="blending" valueReference="38" description="Heuristic: blend the field in with the cubic weight w(d_min)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="hysteresis" valueReference="39" description="Heuristic: switch avoidance on below d_on and off above d_off (off: on whenever d_min &lt; d_on)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="smoothing" valueReference="40" description="Heuristic: low-pass the field (exponential smoothing)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="saturation" valueReference="41" description="Heuristic: bound the field by f_max" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="x" valueReference="42" description="Vehicle position, world x (Quadrotor.x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="y" valueReference="43" description="Vehicle position, world y (Quadrotor.y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="z" valueReference="44" description="Vehicle position, world z (Quadrotor.z)" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="vx" valueReference="45" description="Vehicle velocity, world x (Quadrotor.vx)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="vy" valueReference="46" description="Vehicle velocity, world y (Quadrotor.vy)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="vz" valueReference="47" description="Vehicle velocity, world z (Quadrotor.vz)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="qw" valueReference="48" description="Attitude quaternion w (Quadrotor.qw)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="qx" valueReference="49" description="Attitude quaternion x (Quadrotor.qx)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="qy" valueReference="50" description="Attitude quaternion y (Quadrotor.qy)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="qz" valueReference="51" description="Attitude quaternion z (Quadrotor.qz)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="p" valueReference="52" description="Body rate x (Quadrotor.p)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="q" valueReference="53" description="Body rate y (Quadrotor.q)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="r" valueReference="54" description="Body rate z (Quadrotor.r)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="person_x" valueReference="55" description="Person position x (PersonTarget.x)" causality="input" variability="continuous">
      <Real unit="m" start="1.2"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="person_y" valueReference="56" description="Person position y (PersonTarget.y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="person_z" valueReference="57" description="Person ground level (PersonTarget.z)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="person_vx" valueReference="58" description="Person velocity x (PersonTarget.vx)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="person_vy" valueReference="59" description="Person velocity y (PersonTarget.vy)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="person_yaw" valueReference="60" description="Person heading (PersonTarget.yaw)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="person_yaw_rate" valueReference="61" description="Person heading rate (PersonTarget.yaw_rate)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="hit_N" valueReference="62" description="Ray N detects an obstacle (ProximitySensors.hit_N)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="hit_NE" valueReference="63" description="Ray NE detects an obstacle (ProximitySensors.hit_NE)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="hit_E" valueReference="64" description="Ray E detects an obstacle (ProximitySensors.hit_E)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="hit_SE" valueReference="65" description="Ray SE detects an obstacle (ProximitySensors.hit_SE)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="hit_S" valueReference="66" description="Ray S detects an obstacle (ProximitySensors.hit_S)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="hit_SW" valueReference="67" description="Ray SW detects an obstacle (ProximitySensors.hit_SW)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="hit_W" valueReference="68" description="Ray W detects an obstacle (ProximitySensors.hit_W)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="hit_NW" valueReference="69" description="Ray NW detects an obstacle (ProximitySensors.hit_NW)" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="hit_N_x" valueReference="70" description="Detected point of ray N, world x (ProximitySensors.hit_N_x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="hit_N_y" valueReference="71" description="Detected point of ray N, world y (ProximitySensors.hit_N_y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="hit_N_z" valueReference="72" description="Detected point of ray N, world z (ProximitySensors.hit_N_z)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="hit_NE_x" valueReference="73" description="Detected point of ray NE, world x (ProximitySensors.hit_NE_x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="hit_NE_y" valueReference="74" description="Detected point of ray NE, world y (ProximitySensors.hit_NE_y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="hit_NE_z" valueReference="75" description="Detected point of ray NE, world z (ProximitySensors.hit_NE_z)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="hit_E_x" valueReference="76" description="Detected point of ray E, world x (ProximitySensors.hit_E_x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="hit_E_y" valueReference="77" description="Detected point of ray E, world y (ProximitySensors.hit_E_y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="hit_E_z" valueReference="78" description="Detected point of ray E, world z (ProximitySensors.hit_E_z)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="hit_SE_x" valueReference="79" description="Detected point of ray SE, world x (ProximitySensors.hit_SE_x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="hit_SE_y" valueReference="80" description="Detected point of ray SE, world y (ProximitySensors.hit_SE_y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="hit_SE_z" valueReference="81" description="Detected point of ray SE, world z (ProximitySensors.hit_SE_z)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="hit_S_x" valueReference="82" description="Detected point of ray S, world x (ProximitySensors.hit_S_x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="hit_S_y" valueReference="83" description="Detected point of ray S, world y (ProximitySensors.hit_S_y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="hit_S_z" valueReference="84" description="Detected point of ray S, world z (ProximitySensors.hit_S_z)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="hit_SW_x" valueReference="85" description="Detected point of ray SW, world x (ProximitySensors.hit_SW_x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="hit_SW_y" valueReference="86" description="Detected point of ray SW, world y (ProximitySensors.hit_SW_y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="hit_SW_z" valueReference="87" description="Detected point of ray SW, world z (ProximitySensors.hit_SW_z)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="hit_W_x" valueReference="88" description="Detected point of ray W, world x (ProximitySensors.hit_W_x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="hit_W_y" valueReference="89" description="Detected point of ray W, world y (ProximitySensors.hit_W_y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="hit_W_z" valueReference="90" description="Detected point of ray W, world z (ProximitySensors.hit_W_z)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="hit_NW_x" valueReference="91" description="Detected point of ray NW, world x (ProximitySensors.hit_NW_x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="hit_NW_y" valueReference="92" description="Detected point of ray NW, world y (ProximitySensors.hit_NW_y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="hit_NW_z" valueReference="93" description="Detected point of ray NW, world z (ProximitySensors.hit_NW_z)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="d_min" valueReference="94" description="Nearest detection (ProximitySensors.d_min)" causality="input" variability="continuous">
      <Real unit="m" start="5.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="altitude_integral" valueReference="95" description="State: integral of the altitude error" causality="local" variability="continuous" initial="exact">
      <Real unit="m.s" start="0.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="force_x" valueReference="96" description="State: smoothed avoidance reference shift, x" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="force_y" valueReference="97" description="State: smoothed avoidance reference shift, y" causality="local" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="der(altitude_integral)" valueReference="98" description="Altitude error (anti-windup applied)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m" derivative="96"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="der(force_x)" valueReference="99" description="Rate of the smoothed force, x" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="97"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="der(force_y)" valueReference="100" description="Rate of the smoothed force, y" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="98"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="rotor_speed_cmd_1" valueReference="101" description="Speed command of rotor 1 (to Quadrotor.rotor_speed_cmd_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="rotor_speed_cmd_2" valueReference="102" description="Speed command of rotor 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="rotor_speed_cmd_3" valueReference="103" description="Speed command of rotor 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="rotor_speed_cmd_4" valueReference="104" description="Speed command of rotor 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="setpoint_x" valueReference="105" description="Virtual setpoint x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="setpoint_y" valueReference="106" description="Virtual setpoint y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="setpoint_z" valueReference="107" description="Virtual setpoint z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="roll_des" valueReference="108" description="Desired roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="pitch_des" valueReference="109" description="Desired pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="yaw_des" valueReference="110" description="Desired yaw (the person&apos;s heading)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="thrust_cmd" valueReference="111" description="Collective thrust command" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="torque_x" valueReference="112" description="Roll torque command" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="torque_y" valueReference="113" description="Pitch torque command" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="torque_z" valueReference="114" description="Yaw torque command" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="f_rep_x" valueReference="115" description="Raw repulsive component, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="f_rep_y" valueReference="116" description="Raw repulsive component, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="f_vor_x" valueReference="117" description="Raw vortex component, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="f_vor_y" valueReference="118" description="Raw vortex component, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="force_applied_x" valueReference="119" description="Avoidance shift applied to the reference, x (after blending, smoothing, saturation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="force_applied_y" valueReference="120" description="Avoidance shift applied to the reference, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="blend_weight" valueReference="121" description="Blend weight w" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="error_x" valueReference="122" description="Tracking error to the setpoint, x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="error_y" valueReference="123" description="Tracking error to the setpoint, y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="error_z" valueReference="124" description="Tracking error to the setpoint, z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="avoidance_active" valueReference="125" description="Avoidance mode (hysteresis state), changed at samples (CS) and events (ME)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="rho" valueReference="126" description="Vortex direction: +1 counter-clockwise, -1 clockwise, chosen when avoidance engages" causality="local" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="switching_function" valueReference="127" description="Event indicator of the hysteresis: d_min - d_off while active, d_min - d_on otherwise" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="102" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 96 97 98"/>
      <Unknown index="103" dependencies="43 44 45 46 47 48 49 50 51 52 53 55 56 57 58 59 60 61 62 96 97 98"/>
      <Unknown index="104" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 96 97 98"/>
      <Unknown index="105" dependencies="43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98"/>
      <Unknown index="106" dependencies="56 61"/>
      <Unknown index="107" dependencies="57 61"/>
      <Unknown index="108" dependencies="58"/>
      <Unknown index="109" dependencies="43 44 46 47 49 50 51 52 56 57 59 60 61 62 97 98"/>
      <Unknown index="110" dependencies="43 44 46 47 49 50 51 52 56 57 59 60 61 62 97 98"/>
      <Unknown index="111" dependencies="61"/>
      <Unknown index="112" dependencies="45 48 49 50 51 52 58 96"/>
      <Unknown index="113" dependencies="43 44 46 47 49 50 51 52 53 56 57 59 60 61 62 97 98"/>
      <Unknown index="114" dependencies="43 44 46 47 49 50 51 52 54 56 57 59 60 61 62 97 98"/>
      <Unknown index="115" dependencies="49 50 51 52 55 61 62"/>
      <Unknown index="116" dependencies="43 44 63 64 66 67 68 69 70 71 74 75 77 78 80 81 83 84 86 87 89 90 92 93"/>
      <Unknown index="117" dependencies="43 44 64 65 66 67 68 69 70 72 74 75 77 78 80 81 83 84 86 87 89 90 92 93"/>
      <Unknown index="118" dependencies="43 44 64 65 66 67 68 69 70 72 74 75 77 78 80 81 83 84 86 87 89 90 92 93"/>
      <Unknown index="119" dependencies="43 44 63 64 66 67 68 69 70 71 74 75 77 78 80 81 83 84 86 87 89 90 92 93"/>
      <Unknown index="120" dependencies="97"/>
      <Unknown index="121" dependencies="98"/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies="43 56 61"/>
      <Unknown index="124" dependencies="44 57 61"/>
      <Unknown index="125" dependencies="45 58"/>
      <Unknown index="126" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="99" dependencies="45 58"/>
      <Unknown index="100" dependencies="43 44 63 64 65 66 67 68 69 70 71 72 74 75 77 78 80 81 83 84 86 87 89 90 92 93 97"/>
      <Unknown index="101" dependencies="43 44 63 64 65 66 67 68 69 70 71 72 74 75 77 78 80 81 83 84 86 87 89 90 92 93 98"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="99" dependencies="5 45 58"/>
      <Unknown index="100" dependencies="18 19 20 21 25 26 38 43 44 63 64 65 66 67 68 69 70 71 72 74 75 77 78 80 81 83 84 86 87 89 90 92 93 97"/>
      <Unknown index="101" dependencies="18 19 20 21 25 26 38 43 44 63 64 65 66 67 68 69 70 71 72 74 75 77 78 80 81 83 84 86 87 89 90 92 93 98"/>
      <Unknown index="102" dependencies="3 4 5 6 7 8 10 11 12 14 15 16 17 28 29 30 31 32 33 34 35 41 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 96 97 98"/>
      <Unknown index="103" dependencies="3 4 5 6 7 8 10 11 14 15 16 17 28 29 30 32 33 34 35 41 43 44 45 46 47 48 49 50 51 52 53 55 56 57 58 59 60 61 62 96 97 98"/>
      <Unknown index="104" dependencies="3 4 5 6 7 8 10 11 12 14 15 16 17 28 29 30 31 32 33 34 35 41 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 96 97 98"/>
      <Unknown index="105" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 41 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98"/>
      <Unknown index="106" dependencies="3 4 56 61"/>
      <Unknown index="107" dependencies="3 4 57 61"/>
      <Unknown index="108" dependencies="5 58"/>
      <Unknown index="109" dependencies="3 4 10 11 29 41 43 44 46 47 49 50 51 52 56 57 59 60 61 62 97 98"/>
      <Unknown index="110" dependencies="3 4 10 11 12 29 41 43 44 46 47 49 50 51 52 56 57 59 60 61 62 97 98"/>
      <Unknown index="111" dependencies="61"/>
      <Unknown index="112" dependencies="5 6 7 8 28 29 45 48 49 50 51 52 58 96"/>
      <Unknown index="113" dependencies="3 4 10 11 14 15 29 30 41 43 44 46 47 49 50 51 52 53 56 57 59 60 61 62 97 98"/>
      <Unknown index="114" dependencies="3 4 10 11 12 14 15 29 31 41 43 44 46 47 49 50 51 52 54 56 57 59 60 61 62 97 98"/>
      <Unknown index="115" dependencies="16 17 32 49 50 51 52 55 61 62"/>
      <Unknown index="116" dependencies="18 20 21 38 43 44 63 64 66 67 68 69 70 71 74 75 77 78 80 81 83 84 86 87 89 90 92 93"/>
      <Unknown index="117" dependencies="18 20 21 38 43 44 64 65 66 67 68 69 70 72 74 75 77 78 80 81 83 84 86 87 89 90 92 93"/>
      <Unknown index="118" dependencies="19 20 21 38 43 44 64 65 66 67 68 69 70 72 74 75 77 78 80 81 83 84 86 87 89 90 92 93"/>
      <Unknown index="119" dependencies="19 20 21 38 43 44 63 64 66 67 68 69 70 71 74 75 77 78 80 81 83 84 86 87 89 90 92 93"/>
      <Unknown index="120" dependencies="41 97"/>
      <Unknown index="121" dependencies="41 98"/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies="3 4 43 56 61"/>
      <Unknown index="124" dependencies="3 4 44 57 61"/>
      <Unknown index="125" dependencies="5 45 58"/>
      <Unknown index="126" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
