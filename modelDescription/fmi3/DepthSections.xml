<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="DepthSections" instantiationToken="{7da54974-c97b-e499-35c9-059bbc04fe26}" description="Seed 004&apos;s forward camera as a depth camera: a grid of rays cast against a scene, reduced to the seed&apos;s six image sections (minimum depth and occupied fraction of each)" generationTool="quadfmu 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="DepthSections" needsCompletedIntegratorStep="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false"/>
  <CoSimulation modelIdentifier="DepthSections" canHandleVariableCommunicationStepSize="true" hasEventMode="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes, initialization and event handling"/>
    <Category name="logStatusWarning" description="Calls that return Warning"/>
    <Category name="logStatusError" description="Calls that return Error or Fatal, with the reason"/>
    <Category name="logAll" description="Every call, with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="internal_step" valueReference="1" description="Co-Simulation: fixed step of the internal RK4 solver (ignored in Model Exchange, and by sampled models, which step at their sample period)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" max="0.1" start="0.001"/>
    <String name="scene" valueReference="2" description="Scene (the rays are cast against it): a bundled name (open, forest-sparse, forest-dense, corridor, city, seed001-city, seed001-three-obstacles, seed001-local-minimum, seed002-formation) or a path to a scene JSON file" causality="parameter" variability="fixed" initial="exact">
      <Start value="forest-sparse"/>
    </String>
    <Float64 name="horizontal_fov" valueReference="3" description="Full horizontal field of view (the seed gives none: 90 deg)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="0.001" max="3.1" start="1.5707963267948966"/>
    <Float64 name="vertical_fov" valueReference="4" description="Full vertical field of view (60 deg)" causality="parameter" variability="fixed" initial="exact" unit="rad" displayUnit="deg" min="0.001" max="3.1" start="1.0471975511965976"/>
    <Int32 name="columns" valueReference="5" description="Rays across the image (3 .. 64); columns x rows rays are cast per sample" causality="parameter" variability="fixed" initial="exact" min="3" max="64" start="32"/>
    <Int32 name="rows" valueReference="6" description="Rays down the image (3 .. 48)" causality="parameter" variability="fixed" initial="exact" min="3" max="48" start="24"/>
    <Float64 name="range_max" valueReference="7" description="Longest depth reported: a ray with no return reads range_max" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10000.0" start="8.0"/>
    <Float64 name="near_clip" valueReference="8" description="Rays start this far from the vehicle centre (the body radius: the vehicle never sees itself); below range_max" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="10000.0" start="0.3"/>
    <Float64 name="occupancy_distance" valueReference="9" description="A ray returning closer than this is occupied; at most range_max" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="10000.0" start="3.0"/>
    <Float64 name="top_fraction" valueReference="10" description="Share of the rows in the top sections (I, II, III); round(rows x top_fraction) must lie in 1 .. (rows - 1) / 2, so the optical axis stays in section V" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" max="0.5" start="0.3333333333333333"/>
    <String name="pointing" valueReference="11" description="Where the camera looks: course (level, along the horizontal velocity above course_min_speed, else the heading: the seed&apos;s &apos;oriented always in flight direction&apos;), heading (level, along the body yaw) or body (fixed along body +x, turning with the full attitude)" causality="parameter" variability="fixed" initial="exact">
      <Start value="course"/>
    </String>
    <Float64 name="course_min_speed" valueReference="12" description="pointing = course: below this horizontal speed the camera looks along the heading" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0.0" max="1000.0" start="0.3"/>
    <Float64 name="update_period" valueReference="13" description="Co-Simulation: sample-and-hold period of the reading (0 = every evaluation; the seed&apos;s 10 fps is 0.1); must be 0 in Model Exchange" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1000.0" start="0.0"/>
    <Float64 name="x" valueReference="14" description="Vehicle position, world ENU x (east) (Quadrotor.x)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="y" valueReference="15" description="Vehicle position, world ENU y (north) (Quadrotor.y)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="z" valueReference="16" description="Vehicle position, world ENU z (up) (Quadrotor.z)" causality="input" variability="continuous" unit="m" start="1.5"/>
    <Float64 name="vx" valueReference="17" description="Vehicle velocity, world ENU x (Quadrotor.vx)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vy" valueReference="18" description="Vehicle velocity, world ENU y (Quadrotor.vy)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="vz" valueReference="19" description="Vehicle velocity, world ENU z (Quadrotor.vz)" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="qw" valueReference="20" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component w (Quadrotor.qw)" causality="input" variability="continuous" unit="1" start="1.0"/>
    <Float64 name="qx" valueReference="21" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component x (Quadrotor.qx)" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="qy" valueReference="22" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component y (Quadrotor.qy)" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="qz" valueReference="23" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component z (Quadrotor.qz)" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="min_depth_I" valueReference="24" description="Section I (top left): the smallest depth along its rays; no return anywhere in the section reads range_max" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="min_depth_II" valueReference="25" description="Section II (top centre, above the flight direction): the smallest depth along its rays; no return anywhere in the section reads range_max" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="min_depth_III" valueReference="26" description="Section III (top right): the smallest depth along its rays; no return anywhere in the section reads range_max" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="min_depth_IV" valueReference="27" description="Section IV (bottom left, left of the flight direction): the smallest depth along its rays; no return anywhere in the section reads range_max" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="min_depth_V" valueReference="28" description="Section V (bottom centre, the flight direction): the smallest depth along its rays; no return anywhere in the section reads range_max" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="min_depth_VI" valueReference="29" description="Section VI (bottom right, right of the flight direction): the smallest depth along its rays; no return anywhere in the section reads range_max" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="occupied_I" valueReference="30" description="Section I (top left): the fraction of its rays that return closer than occupancy_distance (0: free; no return counts as free)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="occupied_II" valueReference="31" description="Section II (top centre, above the flight direction): the fraction of its rays that return closer than occupancy_distance (0: free; no return counts as free)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="occupied_III" valueReference="32" description="Section III (top right): the fraction of its rays that return closer than occupancy_distance (0: free; no return counts as free)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="occupied_IV" valueReference="33" description="Section IV (bottom left, left of the flight direction): the fraction of its rays that return closer than occupancy_distance (0: free; no return counts as free)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="occupied_V" valueReference="34" description="Section V (bottom centre, the flight direction): the fraction of its rays that return closer than occupancy_distance (0: free; no return counts as free)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="occupied_VI" valueReference="35" description="Section VI (bottom right, right of the flight direction): the fraction of its rays that return closer than occupancy_distance (0: free; no return counts as free)" causality="output" variability="continuous" initial="calculated" unit="1"/>
    <Float64 name="nearest_depth" valueReference="36" description="The smallest depth over the whole image (range_max when nothing returns)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="camera_azimuth" valueReference="37" description="Azimuth of the optical axis, counter-clockwise from east (world ENU); with pointing = body, the azimuth of body +x" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="held_x" valueReference="38" description="Sample-and-hold: the input x of the last sample" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="held_y" valueReference="39" description="Sample-and-hold: the input y of the last sample" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="held_z" valueReference="40" description="Sample-and-hold: the input z of the last sample" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="held_vx" valueReference="41" description="Sample-and-hold: the input vx of the last sample" causality="local" variability="discrete" initial="calculated" unit="m/s"/>
    <Float64 name="held_vy" valueReference="42" description="Sample-and-hold: the input vy of the last sample" causality="local" variability="discrete" initial="calculated" unit="m/s"/>
    <Float64 name="held_vz" valueReference="43" description="Sample-and-hold: the input vz of the last sample" causality="local" variability="discrete" initial="calculated" unit="m/s"/>
    <Float64 name="held_qw" valueReference="44" description="Sample-and-hold: the input qw of the last sample" causality="local" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="held_qx" valueReference="45" description="Sample-and-hold: the input qx of the last sample" causality="local" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="held_qy" valueReference="46" description="Sample-and-hold: the input qy of the last sample" causality="local" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="held_qz" valueReference="47" description="Sample-and-hold: the input qz of the last sample" causality="local" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="held_sample" valueReference="48" description="Sample-and-hold: 1 + the index of the last sample (0 before the first)" causality="local" variability="discrete" initial="calculated" unit="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="24" dependencies="14 15 16 17 18 20 21 22 23"/>
    <Output valueReference="25" dependencies="14 15 16 17 18 20 21 22 23"/>
    <Output valueReference="26" dependencies="14 15 16 17 18 20 21 22 23"/>
    <Output valueReference="27" dependencies="14 15 16 17 18 20 21 22 23"/>
    <Output valueReference="28" dependencies="14 15 16 17 18 20 21 22 23"/>
    <Output valueReference="29" dependencies="14 15 16 17 18 20 21 22 23"/>
    <Output valueReference="30" dependencies="14 15 16 17 18 20 21 22 23"/>
    <Output valueReference="31" dependencies="14 15 16 17 18 20 21 22 23"/>
    <Output valueReference="32" dependencies="14 15 16 17 18 20 21 22 23"/>
    <Output valueReference="33" dependencies="14 15 16 17 18 20 21 22 23"/>
    <Output valueReference="34" dependencies="14 15 16 17 18 20 21 22 23"/>
    <Output valueReference="35" dependencies="14 15 16 17 18 20 21 22 23"/>
    <Output valueReference="36" dependencies="14 15 16 17 18 20 21 22 23"/>
    <Output valueReference="37" dependencies="17 18 20 21 22 23"/>
    <InitialUnknown valueReference="24" dependencies="2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 20 21 22 23"/>
    <InitialUnknown valueReference="25" dependencies="2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 20 21 22 23"/>
    <InitialUnknown valueReference="26" dependencies="2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 20 21 22 23"/>
    <InitialUnknown valueReference="27" dependencies="2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 20 21 22 23"/>
    <InitialUnknown valueReference="28" dependencies="2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 20 21 22 23"/>
    <InitialUnknown valueReference="29" dependencies="2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 20 21 22 23"/>
    <InitialUnknown valueReference="30" dependencies="2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 20 21 22 23"/>
    <InitialUnknown valueReference="31" dependencies="2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 20 21 22 23"/>
    <InitialUnknown valueReference="32" dependencies="2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 20 21 22 23"/>
    <InitialUnknown valueReference="33" dependencies="2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 20 21 22 23"/>
    <InitialUnknown valueReference="34" dependencies="2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 20 21 22 23"/>
    <InitialUnknown valueReference="35" dependencies="2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 20 21 22 23"/>
    <InitialUnknown valueReference="36" dependencies="2 3 4 5 6 7 8 9 10 11 12 14 15 16 17 18 20 21 22 23"/>
    <InitialUnknown valueReference="37" dependencies="2 3 4 7 8 9 10 11 12 17 18 20 21 22 23"/>
  </ModelStructure>
</fmiModelDescription>
