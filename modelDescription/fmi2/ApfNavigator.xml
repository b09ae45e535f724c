<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ApfNavigator" guid="{e5bf971f-ba82-df2c-f021-7067c8e14d75}" description="Seed 001&apos;s Artificial Potential Field navigation as a reference source: a reference point moved by the normalized attraction to the waypoints and the repulsion of the obstacles within rho0 (the scene&apos;s, or the points the rays return), with the virtual-force or tangential-force escape from local minima and a CBF safety filter; outputs the tracking family&apos;s reference" generationTool="quadfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="ApfNavigator" completedIntegratorStepNotNeeded="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="ApfNavigator" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m4/s">
      <BaseUnit m="4" s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m2/s">
      <BaseUnit m="2" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes, initialization and event handling"/>
    <Category name="logStatusWarning" description="Calls that return Warning"/>
    <Category name="logStatusError" description="Calls that return Error or Fatal, with the reason"/>
    <Category name="logAll" description="Every call, with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="60.0" tolerance="1e-6" stepSize="0.01"/>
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
    <ScalarVariable name="scene" valueReference="2" description="Scene (its obstacles repel): a bundled name (open, forest-sparse, forest-dense, corridor, city, seed001-city, seed001-three-obstacles, seed001-local-minimum, seed002-formation) or a path to a scene JSON file" causality="parameter" variability="fixed" initial="exact">
      <String start="seed001-three-obstacles"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="waypoints" valueReference="3" description="Waypoints &quot;x,y,z; x,y,z; ...&quot; in m (&quot;x,y&quot; flies at cruise_altitude); empty: the scene&apos;s route" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="obstacles" valueReference="4" description="What repels and what the safety filter guards against: scene (the scene&apos;s obstacles, known exactly) or sensors (the points the rays hit_K return at each sample, no memory; the rays must be level, ProximitySensors frame = level or world: docs/tracking-family.md, &quot;Reference sources&quot;)" causality="parameter" variability="fixed" initial="exact">
      <String start="scene"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="escape" valueReference="5" description="Local-minimum escape: none (plain APF), virtual (seed 001&apos;s optimized APF: its repulsion and the virtual force K_vir / rho) or tangential (a force along the obstacle&apos;s surface)" causality="parameter" variability="fixed" initial="exact">
      <String start="none"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="k_att" valueReference="6" description="Attractive gain K_att: the normalized attraction&apos;s magnitude beyond att_norm_distance (seed 001&apos;s city: 1.25)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" max="100.0" start="1.25"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="k_rep" valueReference="7" description="Repulsive gain K_rep of K_rep (1/rho - 1/rho0) / rho^2 (seed 001&apos;s city: 0.5; the virtual variant&apos;s K_rep (1 - rho/rho0) / rho^2 reads it per metre)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m4/s" min="0.0" max="1000.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="rho0" valueReference="8" description="Influence distance rho0 of an obstacle&apos;s repulsion (seed 001&apos;s city: 2 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="100.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="k_vir" valueReference="9" description="Virtual force gain K_vir of K_vir / rho (escape = virtual; seed 001 gives no value)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s" min="0.0" max="1000.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="att_norm_distance" valueReference="10" description="The attraction is K_att (x_d - x) / max(|x_d - x|, att_norm_distance): normalized beyond this distance, linear inside" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="speed_limit" valueReference="11" description="Speed limit of the reference point: v_des = sat(F_tot, speed_limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.01" max="50.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="accel_limit" valueReference="12" description="Acceleration limit of the reference point (its norm; the safety filter&apos;s box per horizontal axis)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.01" max="50.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="response_time" valueReference="13" description="Time constant of the reference velocity following v_des: a = (v_des - v) / response_time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.001" max="100.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="waypoint_radius" valueReference="14" description="The reference moves on to the next waypoint within this distance of the current one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="100.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="arrival_radius" valueReference="15" description="arrived: the reference and the vehicle both within this distance of the last waypoint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="100.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="stall_speed" valueReference="16" description="Local minimum: the reference slower than this with an obstacle within rho0 and the goal not reached ..." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" max="10.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="stall_time" valueReference="17" description="... for this long" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="vehicle_radius" valueReference="18" description="Safety filter: the vehicle&apos;s radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.35"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="safety_margin" valueReference="19" description="Safety filter: margin beyond vehicle_radius (and the vehicle&apos;s lag), to cover how much the tracker&apos;s error grows within a sample" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.25"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="lag_margin_max" valueReference="20" description="Safety filter: the most it widens its margin by the vehicle&apos;s lag behind the reference (0: never)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="barrier_rate" valueReference="21" description="Safety filter: the double pole lambda of the barrier dynamics" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.01" max="100.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="cruise_altitude" valueReference="22" description="Altitude of a waypoint given as &quot;x,y&quot;" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="7.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="heading" valueReference="23" description="The reference heading ref_yaw (held)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="safety_filter" valueReference="24" description="Filter the reference point&apos;s horizontal acceleration (exponential CBF, exact projection) so that it keeps vehicle_radius + safety_margin + filter_lag from every obstacle beside it" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="sample_period" valueReference="25" description="The reference point is stepped every sample_period (Co-Simulation samples, Model Exchange time events)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="1.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="x" valueReference="26" description="Vehicle position, world ENU x (east) (Quadrotor.x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="y" valueReference="27" description="Vehicle position, world ENU y (north) (Quadrotor.y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="z" valueReference="28" description="Vehicle position, world ENU z (up) (Quadrotor.z)" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="vx" valueReference="29" description="Vehicle velocity, world ENU x (Quadrotor.vx)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="vy" valueReference="30" description="Vehicle velocity, world ENU y (Quadrotor.vy)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="vz" valueReference="31" description="Vehicle velocity, world ENU z (Quadrotor.vz)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="hit_N" valueReference="32" description="Ray N has a return (ProximitySensors.hit_N); false = no return, and hit_N_x/y/z are then ignored" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="hit_NE" valueReference="33" description="Ray NE has a return (ProximitySensors.hit_NE); false = no return, and hit_NE_x/y/z are then ignored" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="hit_E" valueReference="34" description="Ray E has a return (ProximitySensors.hit_E); false = no return, and hit_E_x/y/z are then ignored" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="hit_SE" valueReference="35" description="Ray SE has a return (ProximitySensors.hit_SE); false = no return, and hit_SE_x/y/z are then ignored" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="hit_S" valueReference="36" description="Ray S has a return (ProximitySensors.hit_S); false = no return, and hit_S_x/y/z are then ignored" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="hit_SW" valueReference="37" description="Ray SW has a return (ProximitySensors.hit_SW); false = no return, and hit_SW_x/y/z are then ignored" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="hit_W" valueReference="38" description="Ray W has a return (ProximitySensors.hit_W); false = no return, and hit_W_x/y/z are then ignored" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="hit_NW" valueReference="39" description="Ray NW has a return (ProximitySensors.hit_NW); false = no return, and hit_NW_x/y/z are then ignored" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="hit_N_x" valueReference="40" description="Detected point of ray N, world ENU x; read only while hit_N is true (ProximitySensors.hit_N_x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="hit_N_y" valueReference="41" description="Detected point of ray N, world ENU y; read only while hit_N is true (ProximitySensors.hit_N_y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="hit_N_z" valueReference="42" description="Detected point of ray N, world ENU z; read only while hit_N is true (ProximitySensors.hit_N_z)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="hit_NE_x" valueReference="43" description="Detected point of ray NE, world ENU x; read only while hit_NE is true (ProximitySensors.hit_NE_x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="hit_NE_y" valueReference="44" description="Detected point of ray NE, world ENU y; read only while hit_NE is true (ProximitySensors.hit_NE_y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="hit_NE_z" valueReference="45" description="Detected point of ray NE, world ENU z; read only while hit_NE is true (ProximitySensors.hit_NE_z)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="hit_E_x" valueReference="46" description="Detected point of ray E, world ENU x; read only while hit_E is true (ProximitySensors.hit_E_x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="hit_E_y" valueReference="47" description="Detected point of ray E, world ENU y; read only while hit_E is true (ProximitySensors.hit_E_y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="hit_E_z" valueReference="48" description="Detected point of ray E, world ENU z; read only while hit_E is true (ProximitySensors.hit_E_z)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="hit_SE_x" valueReference="49" description="Detected point of ray SE, world ENU x; read only while hit_SE is true (ProximitySensors.hit_SE_x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="hit_SE_y" valueReference="50" description="Detected point of ray SE, world ENU y; read only while hit_SE is true (ProximitySensors.hit_SE_y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="hit_SE_z" valueReference="51" description="Detected point of ray SE, world ENU z; read only while hit_SE is true (ProximitySensors.hit_SE_z)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="hit_S_x" valueReference="52" description="Detected point of ray S, world ENU x; read only while hit_S is true (ProximitySensors.hit_S_x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="hit_S_y" valueReference="53" description="Detected point of ray S, world ENU y; read only while hit_S is true (ProximitySensors.hit_S_y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="hit_S_z" valueReference="54" description="Detected point of ray S, world ENU z; read only while hit_S is true (ProximitySensors.hit_S_z)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="hit_SW_x" valueReference="55" description="Detected point of ray SW, world ENU x; read only while hit_SW is true (ProximitySensors.hit_SW_x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="hit_SW_y" valueReference="56" description="Detected point of ray SW, world ENU y; read only while hit_SW is true (ProximitySensors.hit_SW_y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="hit_SW_z" valueReference="57" description="Detected point of ray SW, world ENU z; read only while hit_SW is true (ProximitySensors.hit_SW_z)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="hit_W_x" valueReference="58" description="Detected point of ray W, world ENU x; read only while hit_W is true (ProximitySensors.hit_W_x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="hit_W_y" valueReference="59" description="Detected point of ray W, world ENU y; read only while hit_W is true (ProximitySensors.hit_W_y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="hit_W_z" valueReference="60" description="Detected point of ray W, world ENU z; read only while hit_W is true (ProximitySensors.hit_W_z)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="hit_NW_x" valueReference="61" description="Detected point of ray NW, world ENU x; read only while hit_NW is true (ProximitySensors.hit_NW_x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="hit_NW_y" valueReference="62" description="Detected point of ray NW, world ENU y; read only while hit_NW is true (ProximitySensors.hit_NW_y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="hit_NW_z" valueReference="63" description="Detected point of ray NW, world ENU z; read only while hit_NW is true (ProximitySensors.hit_NW_z)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="ref_x" valueReference="64" description="Reference position, world ENU x (east); to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="ref_y" valueReference="65" description="Reference position, world ENU y (north); to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="ref_z" valueReference="66" description="Reference position, world ENU z (up); to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="ref_vx" valueReference="67" description="Reference velocity, world ENU x; to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="ref_vy" valueReference="68" description="Reference velocity, world ENU y; to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="ref_vz" valueReference="69" description="Reference velocity, world ENU z; to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="ref_ax" valueReference="70" description="Reference acceleration (feed-forward), world ENU x; to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="ref_ay" valueReference="71" description="Reference acceleration (feed-forward), world ENU y; to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="ref_az" valueReference="72" description="Reference acceleration (feed-forward), world ENU z; to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="ref_jx" valueReference="73" description="Reference jerk, world ENU x (optional: leave 0 when the source has none); to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="ref_jy" valueReference="74" description="Reference jerk, world ENU y (optional: leave 0 when the source has none); to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="ref_jz" valueReference="75" description="Reference jerk, world ENU z (optional: leave 0 when the source has none); to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="ref_yaw" valueReference="76" description="Reference heading: the ZYX yaw, counter-clockwise from world x (east) seen from above; to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="ref_yaw_rate" valueReference="77" description="Rate of ref_yaw; to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="f_att_x" valueReference="78" description="Attractive force (normalized) at the reference point, world x, read as a velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="f_att_y" valueReference="79" description="Attractive force (normalized) at the reference point, world y, read as a velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="f_att_z" valueReference="80" description="Attractive force (normalized) at the reference point, world z, read as a velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="f_rep_x" valueReference="81" description="Repulsive force (sum over the obstacles within rho0) at the reference point, world x, read as a velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="f_rep_y" valueReference="82" description="Repulsive force (sum over the obstacles within rho0) at the reference point, world y, read as a velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="f_rep_z" valueReference="83" description="Repulsive force (sum over the obstacles within rho0) at the reference point, world z, read as a velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="f_esc_x" valueReference="84" description="Escape force (virtual or tangential; 0 unless escaping) at the reference point, world x, read as a velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="f_esc_y" valueReference="85" description="Escape force (virtual or tangential; 0 unless escaping) at the reference point, world y, read as a velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="f_esc_z" valueReference="86" description="Escape force (virtual or tangential; 0 unless escaping) at the reference point, world z, read as a velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="clearance" valueReference="87" description="The reference point&apos;s clearance to the nearest obstacle within the query range (the largest double when none is)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="lag" valueReference="88" description="The vehicle&apos;s distance from the reference position (what the tracker has yet to close; the safety filter widens its margin by its planar part at the last sample, filter_lag)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="filter_correction" valueReference="89" description="What the safety filter changed in the reference point&apos;s horizontal acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="arrived" valueReference="90" description="The reference and the vehicle are both within arrival_radius of the last waypoint (latched)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="stalled" valueReference="91" description="A local minimum is detected: plain APF while it holds, with an escape until the escape ends" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="escaping" valueReference="92" description="The escape force is on" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="waypoint_index" valueReference="93" description="The waypoint sought (0-based)" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="point_x" valueReference="94" description="Reference point at the last sample: position, world x" causality="local" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="point_y" valueReference="95" description="Reference point at the last sample: position, world y" causality="local" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="point_z" valueReference="96" description="Reference point at the last sample: position, world z" causality="local" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="point_vx" valueReference="97" description="Reference point at the last sample: velocity, world x" causality="local" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="point_vy" valueReference="98" description="Reference point at the last sample: velocity, world y" causality="local" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="point_vz" valueReference="99" description="Reference point at the last sample: velocity, world z" causality="local" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="point_ax" valueReference="100" description="Reference point at the last sample: acceleration held until the next sample, world x" causality="local" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="point_ay" valueReference="101" description="Reference point at the last sample: acceleration held until the next sample, world y" causality="local" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="point_az" valueReference="102" description="Reference point at the last sample: acceleration held until the next sample, world z" causality="local" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="update_time" valueReference="103" description="Time of the last sample" causality="local" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="stall_timer" valueReference="104" description="How long the stall condition has held" causality="local" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="escape_side" valueReference="105" description="The escape&apos;s side: +1 counter-clockwise, -1 clockwise seen from above, 0 not escaping" causality="local" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="first_stall" valueReference="106" description="Time the first local minimum was detected (-1: none yet)" causality="local" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="filter_lag" valueReference="107" description="The vehicle&apos;s planar distance from the reference point at the last sample, at most lag_margin_max: the safety filter widens its margin by it" causality="local" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="83" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="84" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="85" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="86" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="87" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="88" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="89" dependencies="27 28 29"/>
      <Unknown index="90" dependencies="33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="65" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
      <Unknown index="66" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 28"/>
      <Unknown index="67" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 29"/>
      <Unknown index="68" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 30"/>
      <Unknown index="69" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 31"/>
      <Unknown index="70" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 32"/>
      <Unknown index="71" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="72" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="73" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="74" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="75" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="76" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="77" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="78" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="79" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="80" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="81" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="82" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="83" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="84" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="85" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="86" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="87" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="88" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="89" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29"/>
      <Unknown index="90" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64"/>
      <Unknown index="91" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="92" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
      <Unknown index="93" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
