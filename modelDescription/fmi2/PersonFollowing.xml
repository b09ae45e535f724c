<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PersonFollowing" guid="{e4d5cd2f-0d8c-7370-436f-56fcc69d90ad}" description="The person-following closed loop (Quadrotor, ProximitySensors, PersonTarget, FollowController) in one Co-Simulation FMU, with the metrics as outputs" generationTool="quadfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PersonFollowing" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="false" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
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
  <DefaultExperiment startTime="0.0" stopTime="36.0" tolerance="1e-6" stepSize="0.002"/>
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
    <ScalarVariable name="scene" valueReference="2" description="Scene: a bundled name or a path (for the sensors and the person)" causality="parameter" variability="fixed" initial="exact">
      <String start="forest-sparse"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="person_seed" valueReference="3" description="Seed of the person&apos;s RRT-Connect planner" causality="parameter" variability="fixed" initial="exact">
      <Integer start="5678"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="avoidance_enabled" valueReference="4" description="FollowController: apply the avoidance field" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="blending" valueReference="5" description="FollowController heuristic: blending" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="hysteresis" valueReference="6" description="FollowController heuristic: hysteresis" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="smoothing" valueReference="7" description="FollowController heuristic: smoothing" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="saturation" valueReference="8" description="FollowController heuristic: saturation" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="follow_dist" valueReference="9" description="Follow distance (FollowController and the follow-error metric)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="1.2"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="altitude" valueReference="10" description="Desired altitude above the person&apos;s ground" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="drone_radius" valueReference="11" description="Drone radius for the clearance metric" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="10.0" start="0.35"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="clearance_threshold" valueReference="12" description="Clearance below which time is counted" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="x" valueReference="13" description="Drone position, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="y" valueReference="14" description="Drone position, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="z" valueReference="15" description="Drone position, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="roll" valueReference="16" description="Drone roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="pitch" valueReference="17" description="Drone pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="yaw" valueReference="18" description="Drone yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="person_x" valueReference="19" description="Person position, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="person_y" valueReference="20" description="Person position, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="person_yaw" valueReference="21" description="Person heading" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="follow_error" valueReference="22" description="|planar distance(drone, person) - follow_dist|" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="clearance" valueReference="23" description="Exact clearance: distance to the nearest obstacle surface minus the drone radius" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="min_clearance" valueReference="24" description="Smallest clearance so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="time_below_threshold" valueReference="25" description="Time spent with clearance below clearance_threshold" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="avoidance_switches" valueReference="26" description="Number of avoidance on/off switches so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="saturation_time" valueReference="27" description="Time with any rotor command at its speed limit" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="longest_saturation" valueReference="28" description="Longest stretch with a rotor command at its speed limit" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="last_avoidance_time" valueReference="29" description="Last time the avoidance was active (-1 before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="saturation_stretch" valueReference="30" description="Length of the current saturation stretch" causality="local" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="collision" valueReference="31" description="True once the clearance has been negative" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="avoidance_active" valueReference="32" description="The controller&apos;s avoidance mode" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="arrived" valueReference="33" description="The person has reached the goal" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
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
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="14" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="15" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="16" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="17" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="18" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="19" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="20" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="21" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="22" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="23" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="24" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="25" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="26" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="27" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="28" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="29" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="30" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="32" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="33" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
      <Unknown index="34" dependencies="2 3 4 5 6 7 8 9 10 11 12 13"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
