<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PersonFollowing" guid="{21e48333-7192-00d6-843d-c7291c6363c3}" description="The person-following closed loop (Quadrotor, ProximitySensors, PersonTarget, FollowController) in one Co-Simulation FMU, with the metrics as outputs" generationTool="quadfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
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
    <ScalarVariable name="loop_walk" valueReference="4" description="The person walks the route as a closed loop (back to the start and on, never arriving)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="avoidance_enabled" valueReference="5" description="FollowController: apply the avoidance field" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="blending" valueReference="6" description="FollowController heuristic: blending" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="hysteresis" valueReference="7" description="FollowController heuristic: hysteresis" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="smoothing" valueReference="8" description="FollowController heuristic: smoothing" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="saturation" valueReference="9" description="FollowController heuristic: saturation" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="follow_dist" valueReference="10" description="Follow distance (FollowController and the follow-error metric)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="1.2"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="altitude" valueReference="11" description="Desired altitude above the person&apos;s ground" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="drone_radius" valueReference="12" description="Drone radius for the clearance metric" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="10.0" start="0.35"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="clearance_threshold" valueReference="13" description="Clearance below which time is counted" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="x" valueReference="14" description="Drone position, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="y" valueReference="15" description="Drone position, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="z" valueReference="16" description="Drone position, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="roll" valueReference="17" description="Drone roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="pitch" valueReference="18" description="Drone pitch" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="yaw" valueReference="19" description="Drone yaw" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="attitude_norm_error" valueReference="20" description="| |q| - 1 | of the plant&apos;s attitude quaternion (held near 0 by its norm stabilization)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="person_x" valueReference="21" description="Person position, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="person_y" valueReference="22" description="Person position, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="person_yaw" valueReference="23" description="Person heading" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="follow_error" valueReference="24" description="|planar distance(drone, person) - follow_dist|" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="clearance" valueReference="25" description="Exact clearance: distance to the nearest obstacle surface minus the drone radius" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="min_clearance" valueReference="26" description="Smallest clearance so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="time_below_threshold" valueReference="27" description="Time spent with clearance below clearance_threshold" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="avoidance_switches" valueReference="28" description="Number of avoidance on/off switches so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="saturation_time" valueReference="29" description="Time with any rotor command at its speed limit" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="longest_saturation" valueReference="30" description="Longest stretch with a rotor command at its speed limit" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="last_avoidance_time" valueReference="31" description="Last time the avoidance was active (-1 before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="saturation_stretch" valueReference="32" description="Length of the current saturation stretch" causality="local" variability="discrete" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="collision" valueReference="33" description="True once the clearance has been negative" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="avoidance_active" valueReference="34" description="The controller&apos;s avoidance mode" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="arrived" valueReference="35" description="The person has reached the goal" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="15" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="16" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="17" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="18" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="19" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="20" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="21" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="22" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="23" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="24" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="25" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="26" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="27" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="28" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="29" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="30" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="31" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="32" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="34" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="35" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
      <Unknown index="36" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
