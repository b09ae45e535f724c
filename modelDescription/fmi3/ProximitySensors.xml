<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ProximitySensors" instantiationToken="{8474a548-6f27-ad53-1619-21ea6639d59e}" description="Eight proximity rays (N, NE, E, SE, S, SW, W, NW) cast against a scene, with self-filter, noise and dropout, plus d_min and the exact clearance" generationTool="quadfmu 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="ProximitySensors" needsCompletedIntegratorStep="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false"/>
  <CoSimulation modelIdentifier="ProximitySensors" canHandleVariableCommunicationStepSize="true" hasEventMode="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false"/>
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
    <Float64 name="max_range" valueReference="3" description="Longest range a ray reports; no return is range = max_range with hit = false" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.001" max="10000.0" start="5.0"/>
    <String name="frame" valueReference="4" description="Ray frame: body (rays turn with the full attitude, as in the seed), level (yaw only), world (fixed compass)" causality="parameter" variability="fixed" initial="exact">
      <Start value="body"/>
    </String>
    <Float64 name="body_radius" valueReference="5" description="Self-filter: surfaces closer than this to the vehicle center are ignored" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1000.0" start="0.35"/>
    <Float64 name="range_noise_std" valueReference="6" description="Standard deviation of the Gaussian noise added to every detected range" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1000.0" start="0.0"/>
    <Float64 name="dropout_probability" valueReference="7" description="Probability that a ray reports no return" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" max="1.0" start="0.0"/>
    <Int32 name="noise_seed" valueReference="8" description="Seed of the counter-based noise and dropout (a hash of seed, ray and sample index)" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Float64 name="update_period" valueReference="9" description="Co-Simulation: sample-and-hold period of the readings (0 = every evaluation); must be 0 in Model Exchange" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="1000.0" start="0.0"/>
    <Float64 name="x" valueReference="10" description="Vehicle position, world ENU x (east) (Quadrotor.x)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="y" valueReference="11" description="Vehicle position, world ENU y (north) (Quadrotor.y)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="z" valueReference="12" description="Vehicle position, world ENU z (up) (Quadrotor.z)" causality="input" variability="continuous" unit="m" start="1.5"/>
    <Float64 name="qw" valueReference="13" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component w (Quadrotor.qw)" causality="input" variability="continuous" unit="1" start="1.0"/>
    <Float64 name="qx" valueReference="14" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component x (Quadrotor.qx)" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="qy" valueReference="15" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component y (Quadrotor.qy)" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="qz" valueReference="16" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component z (Quadrotor.qz)" causality="input" variability="continuous" unit="1" start="0.0"/>
    <Float64 name="range_N" valueReference="17" description="Range of the north (+y) ray from the vehicle center; max_range when there is no return" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="range_NE" valueReference="18" description="Range of the north-east ray from the vehicle center; max_range when there is no return" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="range_E" valueReference="19" description="Range of the east (+x) ray from the vehicle center; max_range when there is no return" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="range_SE" valueReference="20" description="Range of the south-east ray from the vehicle center; max_range when there is no return" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="range_S" valueReference="21" description="Range of the south (-y) ray from the vehicle center; max_range when there is no return" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="range_SW" valueReference="22" description="Range of the south-west ray from the vehicle center; max_range when there is no return" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="range_W" valueReference="23" description="Range of the west (-x) ray from the vehicle center; max_range when there is no return" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="range_NW" valueReference="24" description="Range of the north-west ray from the vehicle center; max_range when there is no return" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Boolean name="hit_N" valueReference="25" description="True when the north (+y) ray detects an obstacle within max_range" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="hit_NE" valueReference="26" description="True when the north-east ray detects an obstacle within max_range" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="hit_E" valueReference="27" description="True when the east (+x) ray detects an obstacle within max_range" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="hit_SE" valueReference="28" description="True when the south-east ray detects an obstacle within max_range" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="hit_S" valueReference="29" description="True when the south (-y) ray detects an obstacle within max_range" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="hit_SW" valueReference="30" description="True when the south-west ray detects an obstacle within max_range" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="hit_W" valueReference="31" description="True when the west (-x) ray detects an obstacle within max_range" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="hit_NW" valueReference="32" description="True when the north-west ray detects an obstacle within max_range" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="hit_N_x" valueReference="33" description="Detected point of the north (+y) ray, world ENU x (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_N_y" valueReference="34" description="Detected point of the north (+y) ray, world ENU y (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_N_z" valueReference="35" description="Detected point of the north (+y) ray, world ENU z (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_NE_x" valueReference="36" description="Detected point of the north-east ray, world ENU x (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_NE_y" valueReference="37" description="Detected point of the north-east ray, world ENU y (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_NE_z" valueReference="38" description="Detected point of the north-east ray, world ENU z (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_E_x" valueReference="39" description="Detected point of the east (+x) ray, world ENU x (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_E_y" valueReference="40" description="Detected point of the east (+x) ray, world ENU y (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_E_z" valueReference="41" description="Detected point of the east (+x) ray, world ENU z (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_SE_x" valueReference="42" description="Detected point of the south-east ray, world ENU x (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_SE_y" valueReference="43" description="Detected point of the south-east ray, world ENU y (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_SE_z" valueReference="44" description="Detected point of the south-east ray, world ENU z (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_S_x" valueReference="45" description="Detected point of the south (-y) ray, world ENU x (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_S_y" valueReference="46" description="Detected point of the south (-y) ray, world ENU y (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_S_z" valueReference="47" description="Detected point of the south (-y) ray, world ENU z (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_SW_x" valueReference="48" description="Detected point of the south-west ray, world ENU x (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_SW_y" valueReference="49" description="Detected point of the south-west ray, world ENU y (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_SW_z" valueReference="50" description="Detected point of the south-west ray, world ENU z (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_W_x" valueReference="51" description="Detected point of the west (-x) ray, world ENU x (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_W_y" valueReference="52" description="Detected point of the west (-x) ray, world ENU y (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_W_z" valueReference="53" description="Detected point of the west (-x) ray, world ENU z (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_NW_x" valueReference="54" description="Detected point of the north-west ray, world ENU x (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_NW_y" valueReference="55" description="Detected point of the north-west ray, world ENU y (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="hit_NW_z" valueReference="56" description="Detected point of the north-west ray, world ENU z (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="d_min" valueReference="57" description="Smallest range over the eight rays (seed 000&apos;s d_min); max_range when no ray detects anything" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="nearest_x" valueReference="58" description="The detected point nearest to the vehicle, world x (the vehicle position when nothing is detected)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="nearest_y" valueReference="59" description="The detected point nearest to the vehicle, world y" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="nearest_z" valueReference="60" description="The detected point nearest to the vehicle, world z" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="clearance" valueReference="61" description="Ground truth, not a sensor: exact distance from the vehicle center to the nearest obstacle surface, negative inside; the scene&apos;s bounds diagonal when it has no obstacles" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="held_x" valueReference="62" description="Sample-and-hold: the position x of the last sample" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="held_y" valueReference="63" description="Sample-and-hold: the position y of the last sample" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="held_z" valueReference="64" description="Sample-and-hold: the position z of the last sample" causality="local" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="held_qw" valueReference="65" description="Sample-and-hold: the attitude qw of the last sample" causality="local" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="held_qx" valueReference="66" description="Sample-and-hold: the attitude qx of the last sample" causality="local" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="held_qy" valueReference="67" description="Sample-and-hold: the attitude qy of the last sample" causality="local" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="held_qz" valueReference="68" description="Sample-and-hold: the attitude qz of the last sample" causality="local" variability="discrete" initial="calculated" unit="1"/>
    <Float64 name="held_sample" valueReference="69" description="Sample-and-hold: 1 + the index of the last sample (0 before the first)" causality="local" variability="discrete" initial="calculated" unit="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="17" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="18" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="19" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="20" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="21" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="22" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="23" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="24" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="25" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="26" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="27" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="28" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="29" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="30" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="31" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="32" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="33" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="34" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="35" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="36" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="37" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="38" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="39" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="40" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="41" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="42" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="43" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="44" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="45" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="46" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="47" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="48" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="49" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="50" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="51" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="52" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="53" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="54" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="55" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="56" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="57" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="58" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="59" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="60" dependencies="10 11 12 13 14 15 16"/>
    <Output valueReference="61" dependencies="10 11 12"/>
    <InitialUnknown valueReference="17" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="18" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="19" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="20" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="21" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="22" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="23" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="24" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="25" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="26" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="27" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="28" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="29" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="30" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="31" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="32" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="33" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="34" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="35" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="36" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="37" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="38" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="39" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="40" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="41" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="42" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="43" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="44" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="45" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="46" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="47" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="48" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="49" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="50" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="51" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="52" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="53" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="54" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="55" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="56" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="57" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="58" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="59" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="60" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="61" dependencies="2 4 10 11 12"/>
  </ModelStructure>
</fmiModelDescription>
