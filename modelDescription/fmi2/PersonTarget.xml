<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PersonTarget" guid="{0d876cae-f453-7214-41b7-3807c30a18c5}" description="The walking person: a seeded RRT-Connect (or seed 002 Q-learning) path through the scene, Bezier-smoothed, walked at constant speed with bounded acceleration, yaw along the tangent" generationTool="quadfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="PersonTarget" completedIntegratorStepNotNeeded="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="PersonTarget" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes, initialization and event handling"/>
    <Category name="logStatusWarning" description="Calls that return Warning"/>
    <Category name="logStatusError" description="Calls that return Error or Fatal, with the reason"/>
    <Category name="logAll" description="Every call, with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="40.0" tolerance="1e-6" stepSize="0.01"/>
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
    <ScalarVariable name="scene" valueReference="2" description="Scene (the person walks around its obstacles): a bundled name (open, forest-sparse, forest-dense, corridor, city, seed001-city, seed001-three-obstacles, seed001-local-minimum, seed002-formation) or a path to a scene JSON file" causality="parameter" variability="fixed" initial="exact">
      <String start="forest-sparse"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="endpoints_from_scene" valueReference="3" description="Walk from the scene&apos;s person start to its goal (false: use start_x/start_y and goal_x/goal_y)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="start_x" valueReference="4" description="Start of the walk, world x (used when endpoints_from_scene is false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-15.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="start_y" valueReference="5" description="Start of the walk, world y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="goal_x" valueReference="6" description="Goal of the walk, world x (used when endpoints_from_scene is false)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="15.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="goal_y" valueReference="7" description="Goal of the walk, world y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="waypoints" valueReference="8" description="Points to pass between start and goal, &quot;x1,y1; x2,y2; ...&quot; in m (corners near them are rounded)" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="loop_walk" valueReference="9" description="Walk the route as a closed loop (back to the start and on, never arriving)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="seed" valueReference="10" description="Seed of the planner: RRT-Connect&apos;s sampler (seed 000: 5678) or Q-learning&apos;s exploration" causality="parameter" variability="fixed" initial="exact">
      <Integer start="5678"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="planner" valueReference="11" description="Search of each leg: rrt-connect (seed 000) or q-learning (seed 002&apos;s Q-learning on a planar grid of q_cell over the scene&apos;s bounds, its alpha 0.1, gamma 0.8 and epsilon 0.1; the greedy path is then pruned and rounded like RRT-Connect&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <String start="rrt-connect"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="q_cell" valueReference="12" description="planner = q-learning: the grid spacing; nodes closer than person_radius + 0.05 m + q_cell / sqrt(2) to an obstacle are obstacle nodes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.05" max="100.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="q_episodes" valueReference="13" description="planner = q-learning: training episodes per leg (seed 002: 600000); charged to plan_time_limit" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000000" start="600000"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="walk_speed" valueReference="14" description="Walking speed between the ramps" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.001" max="20.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="acceleration" valueReference="15" description="Acceleration limit at the start and the stop of the walk" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.001" max="100.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="person_radius" valueReference="16" description="Radius by which obstacles are inflated for the walk" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="10.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="budget" valueReference="17" description="Planning budget: RRT-Connect iterations per leg; an exhausted budget is an Error" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000000" start="20000"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="plan_time_limit" valueReference="18" description="Wall-clock limit of planning at initialization (search, pruning, rounding); passing it, or 3e6 clearance tests, or 1.5e9 obstacle-distance evaluations, is an Error that names the limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.01" max="8.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="smoothing" valueReference="19" description="Round every corner with a quadratic Bezier curve" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="shortcut" valueReference="20" description="Prune the raw RRT-Connect path by shortcuts before smoothing" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="x" valueReference="21" description="Person position, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="y" valueReference="22" description="Person position, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="z" valueReference="23" description="Ground level under the person (the scene&apos;s floor)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="vx" valueReference="24" description="Person velocity, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="vy" valueReference="25" description="Person velocity, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="speed" valueReference="26" description="Person speed along the path" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="yaw" valueReference="27" description="Heading = tangent angle of the path, unwrapped (continuous)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="yaw_rate" valueReference="28" description="Rate of the heading (curvature x speed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="path_length" valueReference="29" description="Length of the smoothed path (one lap in loop mode)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="arrival_time" valueReference="30" description="Time at which the person reaches the goal (a time event in Model Exchange); the largest double (never) in loop mode" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="arrived" valueReference="31" description="True once the person has reached the goal" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="walk_start" valueReference="32" description="Simulation time at which the walk starts (the start time of the experiment)" causality="local" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="22" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="23" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="24" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="25" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="26" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="27" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="28" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="29" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="30" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="31" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
      <Unknown index="32" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
