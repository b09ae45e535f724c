<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PersonFollowing" instantiationToken="{21e48333-7192-00d6-843d-c7291c6363c3}" description="The person-following closed loop (Quadrotor, ProximitySensors, PersonTarget, FollowController) in one Co-Simulation FMU, with the metrics as outputs" generationTool="quadfmu 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="PersonFollowing" canHandleVariableCommunicationStepSize="true" hasEventMode="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" canGetAndSetFMUState="true" canSerializeFMUState="false" providesDirectionalDerivatives="false" providesAdjointDerivatives="false"/>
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
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="internal_step" valueReference="1" description="Co-Simulation: fixed step of the internal RK4 solver (ignored in Model Exchange, and by sampled models, which step at their sample period)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" max="0.1" start="0.001"/>
    <String name="scene" valueReference="2" description="Scene: a bundled name or a path (for the sensors and the person)" causality="parameter" variability="fixed" initial="exact">
      <Start value="forest-sparse"/>
    </String>
    <Int32 name="person_seed" valueReference="3" description="Seed of the person&apos;s RRT-Connect planner" causality="parameter" variability="fixed" initial="exact" start="5678"/>
    <Boolean name="loop_walk" valueReference="4" description="The person walks the route as a closed loop (back to the start and on, never arriving)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="avoidance_enabled" valueReference="5" description="FollowController: apply the avoidance field" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="blending" valueReference="6" description="FollowController heuristic: blending" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="hysteresis" valueReference="7" description="FollowController heuristic: hysteresis" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="smoothing" valueReference="8" description="FollowController heuristic: smoothing" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="saturation" valueReference="9" description="FollowController heuristic: saturation" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="follow_dist" valueReference="10" description="Follow distance (FollowController and the follow-error metric)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="100.0" start="1.2"/>
    <Float64 name="altitude" valueReference="11" description="Desired altitude above the person&apos;s ground" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="100.0" start="1.5"/>
    <Float64 name="drone_radius" valueReference="12" description="Drone radius for the clearance metric" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="10.0" start="0.35"/>
    <Float64 name="clearance_threshold" valueReference="13" description="Clearance below which time is counted" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="100.0" start="0.3"/>
    <Float64 name="x" valueReference="14" description="Drone position, world x" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="y" valueReference="15" description="Drone position, world y" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z" valueReference="16" description="Drone position, world z" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="roll" valueReference="17" description="Drone roll" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pitch" valueReference="18" description="Drone pitch" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="yaw" valueReference="19" description="Drone yaw" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="attitude_norm_error" valueReference="20" description="| |q| - 1 | of the plant&apos;s attitude quaternion (held near 0 by its norm stabilization)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="person_x" valueReference="21" description="Person position, world x" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="person_y" valueReference="22" description="Person position, world y" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="person_yaw" valueReference="23" description="Person heading" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="follow_error" valueReference="24" description="|planar distance(drone, person) - follow_dist|" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="clearance" valueReference="25" description="Exact clearance: distance to the nearest obstacle surface minus the drone radius" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="min_clearance" valueReference="26" description="Smallest clearance so far" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="time_below_threshold" valueReference="27" description="Time spent with clearance below clearance_threshold" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Float64 name="avoidance_switches" valueReference="28" description="Number of avoidance on/off switches so far" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="saturation_time" valueReference="29" description="Time with any rotor command at its speed limit" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Float64 name="longest_saturation" valueReference="30" description="Longest stretch with a rotor command at its speed limit" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Float64 name="last_avoidance_time" valueReference="31" description="Last time the avoidance was active (-1 before the first)" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Float64 name="saturation_stretch" valueReference="32" description="Length of the current saturation stretch" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Boolean name="collision" valueReference="33" description="True once the clearance has been negative" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="avoidance_active" valueReference="34" description="The controller&apos;s avoidance mode" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="arrived" valueReference="35" description="The person has reached the goal" causality="output" variability="discrete" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="29" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <InitialUnknown valueReference="14" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="15" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="16" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="17" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
    <InitialUnknown valueReference="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13"/>
  </ModelStructure>
</fmiModelDescription>
