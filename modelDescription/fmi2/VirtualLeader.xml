<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="VirtualLeader" guid="{2b2d6085-c05c-23a6-ecff-7563d9163d9b}" description="Seed 002&apos;s virtual leader: seeded Q-learning on a 26-connected grid over the scene, its greedy path&apos;s cubic B-spline at constant speed; the tracking family&apos;s reference" generationTool="quadfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="VirtualLeader" completedIntegratorStepNotNeeded="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="VirtualLeader" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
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
    <ScalarVariable name="scene" valueReference="2" description="Scene: a bundled name (seed002-formation: seed 002&apos;s three cylinders) or a path to a scene JSON file" causality="parameter" variability="fixed" initial="exact">
      <String start="seed002-formation"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="start_x" valueReference="3" description="Leader start, world x (seed 002: 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="start_y" valueReference="4" description="Leader start, world y (seed 002: 5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="start_z" valueReference="5" description="Leader start, world z (seed 002: 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="goal_x" valueReference="6" description="Leader goal, world x (seed 002: 30)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="30.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="goal_y" valueReference="7" description="Leader goal, world y (seed 002: 38)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="38.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="goal_z" valueReference="8" description="Leader goal, world z (seed 002: 11)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1000000.0" max="1000000.0" start="11.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="seed" valueReference="9" description="Seed of Q-learning&apos;s exploration (SplitMix64): the same seed gives the same path, bit for bit" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2024"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="episodes" valueReference="10" description="Training episodes (seed 002: 600000); charged to plan_time_limit" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000000" start="600000"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="cell" valueReference="11" description="Grid spacing; nodes from one cell inside the scene&apos;s lower bounds to one inside its upper (seed 002&apos;s 30 x 40 x 15 grid on seed002-formation at 1 m)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.05" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="inflation" valueReference="12" description="Nodes closer than this to an obstacle are obstacle nodes (Lambda_o)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="speed" valueReference="13" description="Leader speed along the B-spline (the seed gives none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.001" max="20.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="yaw" valueReference="14" description="Constant reference heading" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="plan_time_limit" valueReference="15" description="Wall-clock limit of planning at initialization (grid, training, smoothing); passing it is an Error that names the limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.01" max="120.0" start="30.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="ref_x" valueReference="16" description="Reference position, world ENU x (east); seed 002&apos;s virtual leader P_0(t): the Q-learning path&apos;s cubic B-spline at constant speed, a function of time since the start of the experiment (at rest at the start before it and at the goal after the arrival)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="ref_y" valueReference="17" description="Reference position, world ENU y (north); seed 002&apos;s virtual leader P_0(t): the Q-learning path&apos;s cubic B-spline at constant speed, a function of time since the start of the experiment (at rest at the start before it and at the goal after the arrival)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="ref_z" valueReference="18" description="Reference position, world ENU z (up); seed 002&apos;s virtual leader P_0(t): the Q-learning path&apos;s cubic B-spline at constant speed, a function of time since the start of the experiment (at rest at the start before it and at the goal after the arrival)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="ref_vx" valueReference="19" description="Reference velocity, world ENU x; seed 002&apos;s virtual leader P_0(t): the Q-learning path&apos;s cubic B-spline at constant speed, a function of time since the start of the experiment (at rest at the start before it and at the goal after the arrival)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="ref_vy" valueReference="20" description="Reference velocity, world ENU y; seed 002&apos;s virtual leader P_0(t): the Q-learning path&apos;s cubic B-spline at constant speed, a function of time since the start of the experiment (at rest at the start before it and at the goal after the arrival)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="ref_vz" valueReference="21" description="Reference velocity, world ENU z; seed 002&apos;s virtual leader P_0(t): the Q-learning path&apos;s cubic B-spline at constant speed, a function of time since the start of the experiment (at rest at the start before it and at the goal after the arrival)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="ref_ax" valueReference="22" description="Reference acceleration (feed-forward), world ENU x; seed 002&apos;s virtual leader P_0(t): the Q-learning path&apos;s cubic B-spline at constant speed, a function of time since the start of the experiment (at rest at the start before it and at the goal after the arrival)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="ref_ay" valueReference="23" description="Reference acceleration (feed-forward), world ENU y; seed 002&apos;s virtual leader P_0(t): the Q-learning path&apos;s cubic B-spline at constant speed, a function of time since the start of the experiment (at rest at the start before it and at the goal after the arrival)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="ref_az" valueReference="24" description="Reference acceleration (feed-forward), world ENU z; seed 002&apos;s virtual leader P_0(t): the Q-learning path&apos;s cubic B-spline at constant speed, a function of time since the start of the experiment (at rest at the start before it and at the goal after the arrival)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="ref_jx" valueReference="25" description="Reference jerk, world ENU x (optional: leave 0 when the source has none); seed 002&apos;s virtual leader P_0(t): the Q-learning path&apos;s cubic B-spline at constant speed, a function of time since the start of the experiment (at rest at the start before it and at the goal after the arrival)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="ref_jy" valueReference="26" description="Reference jerk, world ENU y (optional: leave 0 when the source has none); seed 002&apos;s virtual leader P_0(t): the Q-learning path&apos;s cubic B-spline at constant speed, a function of time since the start of the experiment (at rest at the start before it and at the goal after the arrival)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="ref_jz" valueReference="27" description="Reference jerk, world ENU z (optional: leave 0 when the source has none); seed 002&apos;s virtual leader P_0(t): the Q-learning path&apos;s cubic B-spline at constant speed, a function of time since the start of the experiment (at rest at the start before it and at the goal after the arrival)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s3"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="ref_yaw" valueReference="28" description="Reference heading: the ZYX yaw, counter-clockwise from world x (east) seen from above; seed 002&apos;s virtual leader P_0(t): the Q-learning path&apos;s cubic B-spline at constant speed, a function of time since the start of the experiment (at rest at the start before it and at the goal after the arrival)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="ref_yaw_rate" valueReference="29" description="Rate of ref_yaw; seed 002&apos;s virtual leader P_0(t): the Q-learning path&apos;s cubic B-spline at constant speed, a function of time since the start of the experiment (at rest at the start before it and at the goal after the arrival)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="min_clearance" valueReference="30" description="The B-spline&apos;s smallest distance to the scene&apos;s obstacles (sampled every 1 cm: at most 5 mm above the true minimum)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="path_length" valueReference="31" description="Length of the B-spline" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="arrival_time" valueReference="32" description="Time at which the leader reaches the goal" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="leader_start" valueReference="33" description="Simulation time at which the leader starts (the start time of the experiment)" causality="local" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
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
      <Unknown index="33" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="17" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="18" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="19" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="20" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="21" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="22" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="23" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="24" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="25" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="26" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="27" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="28" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="29" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="30" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="31" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="32" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="33" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
