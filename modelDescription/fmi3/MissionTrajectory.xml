<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="MissionTrajectory" instantiationToken="{39d88ab3-7c4a-3c8c-f51e-34981486e501}" description="Seed 003&apos;s inspection missions: a vertical ascent, then a square or a circle with smooth yaw (and roll and pitch for the tilting airframe), 7th-degree polynomials continuous through the jerk; the tracking family&apos;s reference" generationTool="quadfmu 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="MissionTrajectory" needsCompletedIntegratorStep="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false"/>
  <CoSimulation modelIdentifier="MissionTrajectory" canHandleVariableCommunicationStepSize="true" hasEventMode="false" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false"/>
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
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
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
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes, initialization and event handling"/>
    <Category name="logStatusWarning" description="Calls that return Warning"/>
    <Category name="logStatusError" description="Calls that return Error or Fatal, with the reason"/>
    <Category name="logAll" description="Every call, with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="40.0" tolerance="1e-6" stepSize="0.002"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="internal_step" valueReference="1" description="Co-Simulation: fixed step of the internal RK4 solver (ignored in Model Exchange, and by sampled models, which step at their sample period)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" max="0.1" start="0.001"/>
    <String name="mission" valueReference="2" description="Seed 003&apos;s mission (Table 1; NED read as ENU x, y with altitude up): coplanar-square (ascent 1 -&gt; 4 m in 10 s, 2 m square sides of 5 s, yaw 0 -&gt; 20 deg, to 40 s), coplanar-circle (ascent, one turn of R = 1 m about (1, 0) in 20 s, to 40 s), tilting-square (ascent with yaw 0 -&gt; 5 deg, 10 s sides with the table&apos;s roll and pitch, to 60 s), tilting-circle (ascent, one turn of R = sqrt(2) m about (1, 1) in 40 s with roll -15 deg sin(alpha) and pitch 15 deg cos(alpha) eased in over 5 s, to 60 s)" causality="parameter" variability="fixed" initial="exact">
      <Start value="coplanar-square"/>
    </String>
    <Float64 name="origin_x" valueReference="3" description="Offset added to the mission&apos;s x (world ENU)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="origin_y" valueReference="4" description="Offset added to the mission&apos;s y (world ENU)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="origin_z" valueReference="5" description="Offset added to the mission&apos;s altitude z (world ENU; the mission starts 1 m above it)" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="ref_x" valueReference="6" description="Reference position, world ENU x (east); seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_y" valueReference="7" description="Reference position, world ENU y (north); seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_z" valueReference="8" description="Reference position, world ENU z (up); seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="ref_vx" valueReference="9" description="Reference velocity, world ENU x; seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vy" valueReference="10" description="Reference velocity, world ENU y; seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_vz" valueReference="11" description="Reference velocity, world ENU z; seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="ref_ax" valueReference="12" description="Reference acceleration (feed-forward), world ENU x; seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_ay" valueReference="13" description="Reference acceleration (feed-forward), world ENU y; seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_az" valueReference="14" description="Reference acceleration (feed-forward), world ENU z; seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="ref_jx" valueReference="15" description="Reference jerk, world ENU x (optional: leave 0 when the source has none); seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jy" valueReference="16" description="Reference jerk, world ENU y (optional: leave 0 when the source has none); seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_jz" valueReference="17" description="Reference jerk, world ENU z (optional: leave 0 when the source has none); seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated" unit="m/s3"/>
    <Float64 name="ref_yaw" valueReference="18" description="Reference heading: the ZYX yaw, counter-clockwise from world x (east) seen from above; seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="ref_yaw_rate" valueReference="19" description="Rate of ref_yaw; seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="ref_yaw_acc" valueReference="20" description="Second derivative of ref_yaw" causality="output" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2"/>
    <Float64 name="ref_roll" valueReference="21" description="Reference roll: 0 on the co-planar missions, where the tracking law sets its own (ZYX, world ENU to body FLU); seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="ref_roll_rate" valueReference="22" description="Rate of ref_roll" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="ref_roll_acc" valueReference="23" description="Second derivative of ref_roll" causality="output" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2"/>
    <Float64 name="ref_pitch" valueReference="24" description="Reference pitch: 0 on the co-planar missions, where the tracking law sets its own (ZYX, world ENU to body FLU); seed 003&apos;s mission (7th-degree polynomials: continuous through the jerk), a function of time since the start of the experiment" causality="output" variability="continuous" initial="calculated" unit="rad" displayUnit="deg"/>
    <Float64 name="ref_pitch_rate" valueReference="25" description="Rate of ref_pitch" causality="output" variability="continuous" initial="calculated" unit="rad/s" displayUnit="deg/s"/>
    <Float64 name="ref_pitch_acc" valueReference="26" description="Second derivative of ref_pitch" causality="output" variability="continuous" initial="calculated" unit="rad/s2" displayUnit="deg/s2"/>
    <Float64 name="mission_end" valueReference="27" description="Time at which the mission ends, its 10 s of dead time included (the outputs hold after it)" causality="output" variability="continuous" initial="calculated" unit="s"/>
    <Float64 name="mission_start" valueReference="28" description="Simulation time at which the mission starts (the start time of the experiment)" causality="local" variability="discrete" initial="calculated" unit="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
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
    <InitialUnknown valueReference="6" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="7" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="8" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="9" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="10" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="11" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="12" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="13" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="14" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="15" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="16" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="17" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="18" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="19" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="20" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="21" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="22" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="23" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="24" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="25" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="26" dependencies="1 2 3 4 5"/>
    <InitialUnknown valueReference="27" dependencies="1 2 3 4 5"/>
  </ModelStructure>
</fmiModelDescription>
