<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ApfNavigator" guid="{e89dab0a-c80d-1f8c-df68-6ea7b8d19863}" description="Seed 001&apos;s Artificial Potential Field navigation as a reference source: a reference point moved by the normalized attraction to the waypoints and the repulsion of the scene&apos;s obstacles within rho0, with the virtual-force or tangential-force escape from local minima and a CBF safety filter; outputs the tracking family&apos;s reference" generationTool="quadfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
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
    <ScalarVariable name="scene" valueReference="2" description="Scene: a bundled name (seed001-city, seed001-three-obstacles, seed001-local-minimum, open, forest-sparse, forest-dense, corridor, city) or a path to a scene JSON file; its obstacles repel" causality="parameter" variability="fixed" initial="exact">
      <String start="seed001-three-obstacles"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="waypoints" valueReference="3" description="Waypoints &quot;x,y,z; x,y,z; ...&quot; in m (&quot;x,y&quot; flies at cruise_altitude); empty: the scene&apos;s route" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="escape" valueReference="4" description="Local-minimum escape: none (plain APF), virtual (seed 001&apos;s optimized APF: its repulsion and the virtual force K_vir / rho) or tangential (a force along the obstacle&apos;s surface)" causality="parameter" variability="fixed" initial="exact">
      <String start="none"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="k_att" valueReference="5" description="Attractive gain K_att: the normalized attraction&apos;s magnitude beyond att_norm_distance (seed 001&apos;s city: 1.25)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" max="100.0" start="1.25"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="k_rep" valueReference="6" description="Repulsive gain K_rep of K_rep (1/rho - 1/rho0) / rho^2 (seed 001&apos;s city: 0.5; the virtual variant&apos;s K_rep (1 - rho/rho0) / rho^2 reads it per metre)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m4/s" min="0.0" max="1000.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="rho0" valueReference="7" description="Influence distance rho0 of an obstacle&apos;s repulsion (seed 001&apos;s city: 2 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="100.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="k_vir" valueReference="8" description="Virtual force gain K_vir of K_vir / rho (escape = virtual; seed 001 gives no value)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s" min="0.0" max="1000.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="att_norm_distance" valueReference="9" description="The attraction is K_att (x_d - x) / max(|x_d - x|, att_norm_distance): normalized beyond this distance, linear inside" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="speed_limit" valueReference="10" description="Speed limit of the reference point: v_des = sat(F_tot, speed_limit)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.01" max="50.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="accel_limit" valueReference="11" description="Acceleration limit of the reference point (its norm; the safety filter&apos;s box per horizontal axis)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.01" max="50.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="response_time" valueReference="12" description="Time constant of the reference velocity following v_des: a = (v_des - v) / response_time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.001" max="100.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="waypoint_radius" valueReference="13" description="The reference moves on to the next waypoint within this distance of the current one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="100.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="arrival_radius" valueReference="14" description="arrived: the reference and the vehicle both within this distance of the last waypoint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.01" max="100.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="stall_speed" valueReference="15" description="Local minimum: the reference slower than this with an obstacle within rho0 and the goal not reached ..." causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" max="10.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="stall_time" valueReference="16" description="... for this long" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="vehicle_radius" valueReference="17" description="Safety filter: the vehicle&apos;s radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.35"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="safety_margin" valueReference="18" description="Safety filter: margin beyond vehicle_radius, to cover the tracker&apos;s error" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.25"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="barrier_rate" valueReference="19" description="Safety filter: the double pole lambda of the barrier dynamics" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="0.01" max="100.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="cruise_altitude" valueReference="20" description="Altitude of a waypoint given as &quot;x,y&quot;" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="7.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="heading" valueReference="21" description="The reference heading ref_yaw (held)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="safety_filter" valueReference="22" description="Filter the reference point&apos;s horizontal acceleration (exponential CBF, exact projection) so that it keeps vehicle_radius + safety_margin from every obstacle beside it" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="sample_period" valueReference="23" description="The reference point is stepped every sample_period (Co-Simulation samples, Model Exchange time events)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="1.0" start="0.01"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="x" valueReference="24" description="Vehicle position, world ENU x (east) (Quadrotor.x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="y" valueReference="25" description="Vehicle position, world ENU y (north) (Quadrotor.y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="z" valueReference="26" description="Vehicle position, world ENU z (up) (Quadrotor.z)" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="vx" valueReference="27" description="Vehicle velocity, world ENU x (Quadrotor.vx)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="vy" valueReference="28" description="Vehicle velocity, world ENU y (Quadrotor.vy)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="vz" valueReference="29" description="Vehicle velocity, world ENU z (Quadrotor.vz)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="ref_x" valueReference="30" description="Reference position, world ENU x (east); to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="ref_y" valueReference="31" description="Reference position, world ENU y (north); to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="ref_z" valueReference="32" description="Reference position, world ENU z (up); to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="ref_vx" valueReference="33" description="Reference velocity, world ENU x; to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="ref_vy" valueReference="34" description="Reference velocity, world ENU y; to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="ref_vz" valueReference="35" description="Reference velocity, world ENU z; to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="ref_ax" valueReference="36" description="Reference acceleration (feed-forward), world ENU x; to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="ref_ay" valueReference="37" description="Reference acceleration (feed-forward), world ENU y; to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="ref_az" valueReference="38" description="Reference acceleration (feed-forward), world ENU z; to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="ref_jx" valueReference="39" description="Reference jerk, world ENU x (optional: leave 0 when the source has none); to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="ref_jy" valueReference="40" description="Reference jerk, world ENU y (optional: leave 0 when the source has none); to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="ref_jz" valueReference="41" description="Reference jerk, world ENU z (optional: leave 0 when the source has none); to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="ref_yaw" valueReference="42" description="Reference heading: the ZYX yaw, counter-clockwise from world x (east) seen from above; to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="ref_yaw_rate" valueReference="43" description="Rate of ref_yaw; to a tracking law&apos;s input of the same name" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="f_att_x" valueReference="44" description="Attractive force (normalized) at the reference point, world x, read as a velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="f_att_y" valueReference="45" description="Attractive force (normalized) at the reference point, world y, read as a velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="f_att_z" valueReference="46" description="Attractive force (normalized) at the reference point, world z, read as a velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="f_rep_x" valueReference="47" description="Repulsive force (sum over the obstacles within rho0) at the reference point, world x, read as a velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="f_rep_y" valueReference="48" description="Repulsive force (sum over the obstacles within rho0) at the reference point, world y, read as a velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="f_rep_z" valueReference="49" description="Repulsive force (sum over the obstacles within rho0) at the reference point, world z, read as a velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="f_esc_x" valueReference="50" description="Escape force (virtual or tangential; 0 unless escaping) at the reference point, world x, read as a velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="f_esc_y" valueReference="51" description="Escape force (virtual or tangential; 0 unless escaping) at the reference point, world y, read as a velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="f_esc_z" valueReference="52" description="Escape force (virtual or tangential; 0 unless escaping) at the reference point, world z, read as a velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="clearance" valueReference="53" description="The reference point&apos;s clearance to the nearest obstacle within the query range (the largest double when none is)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="lag" valueReference="54" description="The vehicle&apos;s distance from the reference position (what the tracker has yet to close; the safety filter&apos;s margin must cover it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="filter_correction" valueReference="55" description="What the safety filter changed in the reference point&apos;s horizontal acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="arrived" valueReference="56" description="The reference and the vehicle are both within arrival_radius of the last waypoint (latched)" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="stalled" valueReference="57" description="A local minimum is detected: plain APF while it holds, with an escape until the escape ends" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="escaping" valueReference="58" description="The escape force is on" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="waypoint_index" valueReference="59" description="The waypoint sought (0-based)" causality="local" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="point_x" valueReference="60" description="Reference point at the last sample: position, world x" causality="local" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="point_y" valueReference="61" description="Reference point at the last sample: position, world y" causality="local" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="point_z" valueReference="62" description="Reference point at the last sample: position, world z" causality="local" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="point_vx" valueReference="63" description="Reference point at the last sample: velocity, world x" causality="local" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="point_vy" valueReference="64" description="Reference point at the last sample: velocity, world y" causality="local" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="point_vz" valueReference="65" description="Reference point at the last sample: velocity, world z" causality="local" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="point_ax" valueReference="66" description="Reference point at the last sample: acceleration held until the next sample, world x" causality="local" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="point_ay" valueReference="67" description="Reference point at the last sample: acceleration held until the next sample, world y" causality="local" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="point_az" valueReference="68" description="Reference point at the last sample: acceleration held until the next sample, world z" causality="local" variability="discrete" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="update_time" valueReference="69" description="Time of the last sample" causality="local" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="stall_timer" valueReference="70" description="How long the stall condition has held" causality="local" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="escape_side" valueReference="71" description="The escape&apos;s side: +1 counter-clockwise, -1 clockwise seen from above, 0 not escaping" causality="local" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="first_stall" valueReference="72" description="Time the first local minimum was detected (-1: none yet)" causality="local" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies="25 26 27"/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="31" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25"/>
      <Unknown index="32" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 26"/>
      <Unknown index="33" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 27"/>
      <Unknown index="34" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 28"/>
      <Unknown index="35" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 29"/>
      <Unknown index="36" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 30"/>
      <Unknown index="37" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="38" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="39" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="40" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="41" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="42" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="43" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="44" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="45" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
      <Unknown index="46" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
      <Unknown index="47" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
      <Unknown index="48" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
      <Unknown index="49" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
      <Unknown index="50" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
      <Unknown index="51" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="52" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="53" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="54" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
      <Unknown index="55" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27"/>
      <Unknown index="56" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
      <Unknown index="57" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="58" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
      <Unknown index="59" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
