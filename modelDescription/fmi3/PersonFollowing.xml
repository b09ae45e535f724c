<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PersonFollowing" instantiationToken="{19c51637-30a6-e03b-c507-58f36087e844}" description="The person-following closed loop (Quadrotor, ProximitySensors, PersonTarget, FollowController, a tracking-family law when tracker is set, and a DepthSections camera when avoidance is fuzzy-sections) in one Co-Simulation FMU, with the metrics as outputs" generationTool="quadfmu 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="PersonFollowing" canHandleVariableCommunicationStepSize="true" hasEventMode="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" canGetAndSetFMUState="true" canSerializeFMUState="false" providesDirectionalDerivatives="false" providesAdjointDerivatives="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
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
  <DefaultExperiment startTime="0.0" stopTime="36.0" tolerance="1e-6" stepSize="0.002"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="internal_step" valueReference="1" description="Co-Simulation: fixed step of the internal RK4 solver (ignored in Model Exchange, and by sampled models, which step at their sample period)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" max="0.1" start="0.001"/>
    <String name="scene" valueReference="2" description="Scene: a bundled name or a path (for the sensors, the camera and the person)" causality="parameter" variability="fixed" initial="exact">
      <Start value="forest-sparse"/>
    </String>
    <Int32 name="person_seed" valueReference="3" description="Seed of the person&apos;s RRT-Connect planner" causality="parameter" variability="fixed" initial="exact" start="5678"/>
    <Boolean name="loop_walk" valueReference="4" description="The person walks the route as a closed loop (back to the start and on, never arriving)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="safety_filter" valueReference="5" description="FollowController: the safety filter on the commanded acceleration (off: seed 000&apos;s method alone)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <String name="setpoint_mode" valueReference="6" description="FollowController: setpoint on the person&apos;s trail (trail) or seed 000&apos;s rigid point behind (behind)" causality="parameter" variability="fixed" initial="exact">
      <Start value="trail"/>
    </String>
    <Float64 name="range_noise_std" valueReference="7" description="ProximitySensors: standard deviation of the range noise" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="10.0" start="0.0"/>
    <Float64 name="dropout_probability" valueReference="8" description="ProximitySensors: probability that a ray reports no return" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" max="1.0" start="0.0"/>
    <Int32 name="noise_seed" valueReference="9" description="ProximitySensors: seed of the noise and dropout" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="yaw_scan" valueReference="10" description="FollowController: amplitude of the yaw scan" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="0.0" max="1.6" start="0.39269908169872414"/>
    <Float64 name="yaw_scan_period" valueReference="11" description="FollowController: period of the yaw scan" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.01" max="1000.0" start="2.5"/>
    <Float64 name="safety_margin" valueReference="12" description="FollowController: margin of the safety filter beyond the body radius" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="10.0" start="0.05"/>
    <Float64 name="memory_merge" valueReference="13" description="FollowController: merge radius of the obstacle memory" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10.0" start="0.05"/>
    <Float64 name="cbf_delay" valueReference="14" description="FollowController: prediction horizon of the safety filter" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1.0" start="0.1"/>
    <Float64 name="cbf_rate" valueReference="15" description="FollowController: pole lambda of the safety filter&apos;s barrier dynamics" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="0.01" max="100.0" start="4.0"/>
    <Boolean name="avoidance_enabled" valueReference="16" description="FollowController: apply the avoidance chosen by avoidance" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <String name="avoidance" valueReference="17" description="FollowController&apos;s avoidance method when avoidance_enabled: vortex (seed 000&apos;s repulsive + vortex field), fuzzy-sections (seed 004&apos;s fuzzy law on a DepthSections camera&apos;s six image sections: the loop gains a DepthSections unit, wiring/person_following_fuzzy.json, or wiring/person_following_tracked_fuzzy.json with tracker set) or apf (seed 001&apos;s repulsion from the rays&apos; points)" causality="parameter" variability="fixed" initial="exact">
      <Start value="vortex"/>
    </String>
    <Boolean name="blending" valueReference="18" description="FollowController heuristic: blending" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="hysteresis" valueReference="19" description="FollowController heuristic: hysteresis" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="smoothing" valueReference="20" description="FollowController heuristic: smoothing" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="saturation" valueReference="21" description="FollowController heuristic: saturation" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="follow_dist" valueReference="22" description="Follow distance (FollowController and the follow-error metric)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="100.0" start="1.2"/>
    <Float64 name="altitude" valueReference="23" description="Desired altitude above the person&apos;s ground" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="100.0" start="1.5"/>
    <Float64 name="drone_radius" valueReference="24" description="Drone radius for the clearance metric" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="10.0" start="0.35"/>
    <Float64 name="clearance_threshold" valueReference="25" description="Clearance below which time is counted" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="100.0" start="0.3"/>
    <Float64 name="x" valueReference="26" description="Drone position, world x" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="y" valueReference="27" description="Drone position, world y" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z" valueReference="28" description="Drone position, world z" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="roll" valueReference="29" description="Drone roll" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="pitch" valueReference="30" description="Drone pitch" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="yaw" valueReference="31" description="Drone yaw" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="attitude_norm_error" valueReference="32" description="| |q| - 1 | of the plant&apos;s attitude quaternion (held near 0 by its norm stabilization)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="person_x" valueReference="33" description="Person position, world x" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="person_y" valueReference="34" description="Person position, world y" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="person_yaw" valueReference="35" description="Person heading" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="follow_error" valueReference="36" description="|planar distance(drone, person) - follow_dist|" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="clearance" valueReference="37" description="Exact clearance: distance to the nearest obstacle surface minus the drone radius" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="min_clearance" valueReference="38" description="Smallest clearance so far" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="time_below_threshold" valueReference="39" description="Time spent with clearance below clearance_threshold" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Float64 name="avoidance_switches" valueReference="40" description="Number of avoidance on/off switches so far" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="saturation_time" valueReference="41" description="Time with any rotor command at its speed limit" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Float64 name="longest_saturation" valueReference="42" description="Longest stretch with a rotor command at its speed limit" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Float64 name="last_avoidance_time" valueReference="43" description="Last time the avoidance was active (-1 before the first)" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Float64 name="saturation_stretch" valueReference="44" description="Length of the current saturation stretch" causality="local" variability="discrete" initial="calculated" unit="s"/>
    <Float64 name="setpoint_x" valueReference="45" description="The controller&apos;s setpoint, world x" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="setpoint_y" valueReference="46" description="The controller&apos;s setpoint, world y" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="setpoint_error" valueReference="47" description="Planar distance from the drone to the controller&apos;s setpoint" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="barrier" valueReference="48" description="The controller&apos;s safety barrier h (distance to the nearest known obstacle point less body radius and margin)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="min_barrier" valueReference="49" description="Smallest barrier so far" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="filter_correction" valueReference="50" description="What the safety filter changed in the commanded acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="filter_active_time" valueReference="51" description="Time with the safety filter&apos;s correction above 0.01 m/s2" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Float64 name="blocked_time" valueReference="52" description="Time the controller reported blocked" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Boolean name="blocked" valueReference="53" description="The controller holds: the trail ahead is impassable for the drone" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="collision" valueReference="54" description="True once the clearance has been negative" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="avoidance_active" valueReference="55" description="The controller&apos;s avoidance mode" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="arrived" valueReference="56" description="The person has reached the goal" causality="output" variability="discrete" initial="calculated"/>
    <String name="tracker" valueReference="57" description="Empty: FollowController flies the drone with seed 000&apos;s cascade (wiring/person_following.json). The identifier of a tracking-family FMU (CascadeTracker, GeometricTracker, HierarchicalTracker, PassivityTracker, AsmcTracker, BacksteppingTracker): FollowController guides and that law flies the drone (wiring/person_following_tracked.json)" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <String name="layout" valueReference="58" description="Quadrotor and FollowController: the rotor layout, &apos;+&apos; (rotor 1 on the nose, seed 000) or &apos;x&apos; (rotor 1 front-right); both units get it, so the mixer always matches the plant" causality="parameter" variability="fixed" initial="exact">
      <Start value="+"/>
    </String>
    <Boolean name="rotor_1_clockwise" valueReference="59" description="Quadrotor and FollowController: rotors 1 and 3 spin clockwise seen from above, 2 and 4 counter-clockwise (false: the other way round)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="wrench_estimator" valueReference="60" description="The tracker&apos;s seed 001 wrench estimator (needs tracker set: FollowController&apos;s own cascade has none)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="force_ext_x" valueReference="61" description="External force on the vehicle, world x (east)" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="force_ext_y" valueReference="62" description="External force on the vehicle, world y (north)" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="force_ext_z" valueReference="63" description="External force on the vehicle, world z (up)" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="torque_ext_x" valueReference="64" description="External torque, body x (forward)" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="torque_ext_y" valueReference="65" description="External torque, body y (left)" causality="input" variability="continuous" unit="N.m" start="0.0"/>
    <Float64 name="torque_ext_z" valueReference="66" description="External torque, body z (up)" causality="input" variability="continuous" unit="N.m" start="0.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="29" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <Output valueReference="39" dependencies=""/>
    <Output valueReference="40" dependencies=""/>
    <Output valueReference="41" dependencies=""/>
    <Output valueReference="42" dependencies=""/>
    <Output valueReference="43" dependencies=""/>
    <Output valueReference="45" dependencies=""/>
    <Output valueReference="46" dependencies=""/>
    <Output valueReference="47" dependencies=""/>
    <Output valueReference="48" dependencies=""/>
    <Output valueReference="49" dependencies=""/>
    <Output valueReference="50" dependencies=""/>
    <Output valueReference="51" dependencies=""/>
    <Output valueReference="52" dependencies=""/>
    <Output valueReference="53" dependencies=""/>
    <Output valueReference="54" dependencies=""/>
    <Output valueReference="55" dependencies=""/>
    <Output valueReference="56" dependencies=""/>
    <InitialUnknown valueReference="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
    <InitialUnknown valueReference="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 57 58 59 60"/>
  </ModelStructure>
</fmiModelDescription>
