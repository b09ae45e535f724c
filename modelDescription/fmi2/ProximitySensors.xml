<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ProximitySensors" guid="{8474a548-6f27-ad53-1619-21ea6639d59e}" description="Eight proximity rays (N, NE, E, SE, S, SW, W, NW) cast against a scene, with self-filter, noise and dropout, plus d_min and the exact clearance" generationTool="quadfmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="ProximitySensors" completedIntegratorStepNotNeeded="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="ProximitySensors" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <!-- index 1 -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="internal_step" valueReference="1" description="Co-Simulation: fixed step of the internal RK4 solver (ignored in Model Exchange, and by sampled models, which step at their sample period)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="0.1" start="0.001"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="scene" valueReference="2" description="Scene (the rays are cast against it): a bundled name (open, forest-sparse, forest-dense, corridor, city, seed001-city, seed001-three-obstacles, seed001-local-minimum, seed002-formation) or a path to a scene JSON file" causality="parameter" variability="fixed" initial="exact">
      <String start="forest-sparse"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="max_range" valueReference="3" description="Longest range a ray reports; no return is range = max_range with hit = false" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="10000.0" start="5.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="frame" valueReference="4" description="Ray frame: body (rays turn with the full attitude, as in the seed), level (yaw only), world (fixed compass)" causality="parameter" variability="fixed" initial="exact">
      <String start="body"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="body_radius" valueReference="5" description="Self-filter: surfaces closer than this to the vehicle center are ignored" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000.0" start="0.35"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="range_noise_std" valueReference="6" description="Standard deviation of the Gaussian noise added to every detected range" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="dropout_probability" valueReference="7" description="Probability that a ray reports no return" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="noise_seed" valueReference="8" description="Seed of the counter-based noise and dropout (a hash of seed, ray and sample index)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="update_period" valueReference="9" description="Co-Simulation: sample-and-hold period of the readings (0 = every evaluation); must be 0 in Model Exchange" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="x" valueReference="10" description="Vehicle position, world ENU x (east) (Quadrotor.x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="y" valueReference="11" description="Vehicle position, world ENU y (north) (Quadrotor.y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="z" valueReference="12" description="Vehicle position, world ENU z (up) (Quadrotor.z)" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="qw" valueReference="13" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component w (Quadrotor.qw)" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="qx" valueReference="14" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component x (Quadrotor.qx)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="qy" valueReference="15" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component y (Quadrotor.qy)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="qz" valueReference="16" description="Attitude quaternion, scalar first (w, x, y, z), rotating body FLU vectors into world ENU: component z (Quadrotor.qz)" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="range_N" valueReference="17" description="Range of the north (+y) ray from the vehicle center; max_range when there is no return" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="range_NE" valueReference="18" description="Range of the north-east ray from the vehicle center; max_range when there is no return" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="range_E" valueReference="19" description="Range of the east (+x) ray from the vehicle center; max_range when there is no return" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="range_SE" valueReference="20" description="Range of the south-east ray from the vehicle center; max_range when there is no return" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="range_S" valueReference="21" description="Range of the south (-y) ray from the vehicle center; max_range when there is no return" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="range_SW" valueReference="22" description="Range of the south-west ray from the vehicle center; max_range when there is no return" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="range_W" valueReference="23" description="Range of the west (-x) ray from the vehicle center; max_range when there is no return" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="range_NW" valueReference="24" description="Range of the north-west ray from the vehicle center; max_range when there is no return" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="hit_N" valueReference="25" description="True when the north (+y) ray detects an obstacle within max_range" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="hit_NE" valueReference="26" description="True when the north-east ray detects an obstacle within max_range" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="hit_E" valueReference="27" description="True when the east (+x) ray detects an obstacle within max_range" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="hit_SE" valueReference="28" description="True when the south-east ray detects an obstacle within max_range" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="hit_S" valueReference="29" description="True when the south (-y) ray detects an obstacle within max_range" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="hit_SW" valueReference="30" description="True when the south-west ray detects an obstacle within max_range" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="hit_W" valueReference="31" description="True when the west (-x) ray detects an obstacle within max_range" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="hit_NW" valueReference="32" description="True when the north-west ray detects an obstacle within max_range" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="hit_N_x" valueReference="33" description="Detected point of the north (+y) ray, world ENU x (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="hit_N_y" valueReference="34" description="Detected point of the north (+y) ray, world ENU y (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="hit_N_z" valueReference="35" description="Detected point of the north (+y) ray, world ENU z (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="hit_NE_x" valueReference="36" description="Detected point of the north-east ray, world ENU x (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="hit_NE_y" valueReference="37" description="Detected point of the north-east ray, world ENU y (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="hit_NE_z" valueReference="38" description="Detected point of the north-east ray, world ENU z (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="hit_E_x" valueReference="39" description="Detected point of the east (+x) ray, world ENU x (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="hit_E_y" valueReference="40" description="Detected point of the east (+x) ray, world ENU y (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="hit_E_z" valueReference="41" description="Detected point of the east (+x) ray, world ENU z (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="hit_SE_x" valueReference="42" description="Detected point of the south-east ray, world ENU x (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="hit_SE_y" valueReference="43" description="Detected point of the south-east ray, world ENU y (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="hit_SE_z" valueReference="44" description="Detected point of the south-east ray, world ENU z (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="hit_S_x" valueReference="45" description="Detected point of the south (-y) ray, world ENU x (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="hit_S_y" valueReference="46" description="Detected point of the south (-y) ray, world ENU y (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="hit_S_z" valueReference="47" description="Detected point of the south (-y) ray, world ENU z (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="hit_SW_x" valueReference="48" description="Detected point of the south-west ray, world ENU x (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="hit_SW_y" valueReference="49" description="Detected point of the south-west ray, world ENU y (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="hit_SW_z" valueReference="50" description="Detected point of the south-west ray, world ENU z (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="hit_W_x" valueReference="51" description="Detected point of the west (-x) ray, world ENU x (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="hit_W_y" valueReference="52" description="Detected point of the west (-x) ray, world ENU y (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="hit_W_z" valueReference="53" description="Detected point of the west (-x) ray, world ENU z (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="hit_NW_x" valueReference="54" description="Detected point of the north-west ray, world ENU x (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="hit_NW_y" valueReference="55" description="Detected point of the north-west ray, world ENU y (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="hit_NW_z" valueReference="56" description="Detected point of the north-west ray, world ENU z (the ray end at max_range when there is no return)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="d_min" valueReference="57" description="Smallest range over the eight rays (seed 000&apos;s d_min); max_range when no ray detects anything" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="nearest_x" valueReference="58" description="The detected point nearest to the vehicle, world x (the vehicle position when nothing is detected)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="nearest_y" valueReference="59" description="The detected point nearest to the vehicle, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="nearest_z" valueReference="60" description="The detected point nearest to the vehicle, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="clearance" valueReference="61" description="Ground truth, not a sensor: exact distance from the vehicle center to the nearest obstacle surface, negative inside; the scene&apos;s bounds diagonal when it has no obstacles" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="held_x" valueReference="62" description="Sample-and-hold: the position x of the last sample" causality="local" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="held_y" valueReference="63" description="Sample-and-hold: the position y of the last sample" causality="local" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="held_z" valueReference="64" description="Sample-and-hold: the position z of the last sample" causality="local" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="held_qw" valueReference="65" description="Sample-and-hold: the attitude qw of the last sample" causality="local" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="held_qx" valueReference="66" description="Sample-and-hold: the attitude qx of the last sample" causality="local" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="held_qy" valueReference="67" description="Sample-and-hold: the attitude qy of the last sample" causality="local" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="held_qz" valueReference="68" description="Sample-and-hold: the attitude qz of the last sample" causality="local" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="held_sample" valueReference="69" description="Sample-and-hold: 1 + the index of the last sample (0 before the first)" causality="local" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="18" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="19" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="20" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="21" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="22" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="23" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="24" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="25" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="26" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="27" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="28" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="29" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="30" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="31" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="32" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="33" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="34" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="35" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="36" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="37" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="38" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="39" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="40" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="41" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="42" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="43" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="44" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="45" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="46" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="47" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="48" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="49" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="50" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="51" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="52" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="53" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="54" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="55" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="56" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="57" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="58" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="59" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="60" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="61" dependencies="11 12 13 14 15 16 17"/>
      <Unknown index="62" dependencies="11 12 13"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="18" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="19" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="20" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="21" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="22" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="23" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="24" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="25" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="26" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="27" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="28" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="29" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="30" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="31" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="32" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="33" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="34" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="35" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="36" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="37" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="38" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="39" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="40" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="41" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="42" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="43" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="44" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="45" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="46" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="47" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="48" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="49" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="50" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="51" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="52" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="53" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="54" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="55" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="56" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="57" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="58" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="59" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="60" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="61" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="62" dependencies="3 5 11 12 13"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
