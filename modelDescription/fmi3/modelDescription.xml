<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="TwoStageGearbox" instantiationToken="{7b6eac45-80dc-de10-ccbd-dddcf3749fba}" description="System at the start values: speed drive with the input end held at the prescribed input.speed (an ideal speed source), output.loadTorque at the output, backlash tooth contact (stageN.mesh.contact), rectangular mesh stiffness in both stages, paper shaft element (95 DOF): the system of &apos;gearbox simulate&apos; (the paper&apos;s own, output end held, is &apos;gearbox simulate --paper&apos;). Finite-element dynamic model of the two-stage spur gear transmission of &apos;Finite Element Modeling of Two-Stage Spur Gear Transmission Systems&apos;: three shafts, four spur gears, two time-varying gear meshes with transmission error, six ball bearings with varying stiffness, Rayleigh damping, Newmark time integration. Speed drive: input.speed prescribed, drive.inputTorque the torque needed; torque drive: input.torque applied, shaft.input.speed integrated. output.loadTorque acts at the output in both. stageN.meshForceStepMax and stageN.meshForceStepMean are the maximum and time mean of each mesh force over the internal steps of every communication step; stageN.meshForce is its sample at the communication point, and a communication step that samples a mesh less than twice per mesh period is warned about once." version="0.1.0" license="MIT" generationTool="gearbox 0.1.0 (Rust, generated from src/fmu/table.rs)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="TwoStageGearbox" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="deg">
      <BaseUnit rad="1" factor="0.017453292519943295"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logCalls" description="Trace of FMI function calls and their arguments (status fmi3OK)"/>
    <Category name="logStatusWarning" description="Messages with status fmi3Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi3Discard"/>
    <Category name="logStatusError" description="Messages with status fmi3Error (always reported)"/>
    <Category name="logStatusFatal" description="Messages with status fmi3Fatal (always reported)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.2" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="2147483647" description="Simulation time (s)" causality="independent" variability="continuous"/>
    <Float64 name="input.speed" valueReference="0" description="Input shaft speed: prescribed in speed drive, initial speed in torque drive" causality="input" variability="continuous" unit="rad/s" displayUnit="rpm" start="52.35987755982988"/>
    <Float64 name="input.torque" valueReference="1" description="Input torque applied at the input end (torque drive only)" causality="input" variability="continuous" unit="N.m" start="11.6"/>
    <Float64 name="output.loadTorque" valueReference="2" description="Load torque at the output end (resisting the drive)" causality="input" variability="continuous" unit="N.m" start="100.0"/>
    <Int32 name="drive" valueReference="3" description="Drive mode: 1 = speed (input.speed prescribed, drive.inputTorque the needed torque), 2 = torque (input.torque applied, shaft.input.speed integrated)" causality="parameter" variability="fixed" min="1" max="2" start="1"/>
    <String name="boundary.torsion" valueReference="4" description="Torsional boundary: auto (speed drive: input_held, torque drive: inertias), free, input_held, output_held, both_held or inertias" causality="parameter" variability="fixed">
      <Start value="auto"/>
    </String>
    <Float64 name="boundary.motorInertia" valueReference="5" description="Motor rotor inertia at the input end (boundary inertias)" causality="parameter" variability="fixed" unit="kg.m2" min="0.0" start="0.005"/>
    <Float64 name="boundary.loadInertia" valueReference="6" description="Load inertia at the output end (boundary inertias)" causality="parameter" variability="fixed" unit="kg.m2" min="0.0" start="0.5"/>
    <Float64 name="solver.timeStep" valueReference="7" description="Internal Newmark time step (each communication step is split into steps of this size, the last one shortened); 5e-6 s gives mesh force maxima converged to 1 % up to 2777 rpm (use 2.5e-6 s up to 5555 rpm)" causality="parameter" variability="fixed" unit="s" min="0.0" start="5e-6"/>
    <Float64 name="solver.newmarkBeta" valueReference="8" description="Newmark beta (0 &lt; beta &lt;= 0.5)" causality="parameter" variability="fixed" min="0.0" max="0.5" start="0.25"/>
    <Float64 name="solver.newmarkGamma" valueReference="9" description="Newmark gamma (&gt;= 0.5)" causality="parameter" variability="fixed" min="0.5" start="0.5"/>
    <String name="shaft.formulation" valueReference="10" description="Shaft element: paper (v, w, theta per node, shear and torsion) or timoshenko" causality="parameter" variability="fixed">
      <Start value="paper"/>
    </String>
    <Float64 name="shaft.youngsModulus" valueReference="11" description="Young&apos;s modulus of the shafts (Timoshenko bending)" causality="parameter" variability="fixed" unit="Pa" min="0.0" start="208000000000.0"/>
    <Float64 name="shaft.shearModulus" valueReference="12" description="Shear modulus of the shafts" causality="parameter" variability="fixed" unit="Pa" min="0.0" start="80000000000.0"/>
    <Float64 name="shaft.density" valueReference="13" description="Density of the shafts" causality="parameter" variability="fixed" unit="kg/m3" min="0.0" start="7850.0"/>
    <Float64 name="shaft.shearCoefficient" valueReference="14" description="Shear coefficient kappa of GA/(kappa l)" causality="parameter" variability="fixed" min="0.0" start="1.1111111111111112"/>
    <Float64 name="shaft.stiffnessFactor" valueReference="15" description="Shaft stiffness factor (1 = nominal)" causality="parameter" variability="fixed" min="0.0" start="1.0"/>
    <Boolean name="shaft.rigid" valueReference="16" description="Rigid shafts: shaft stiffness times shaft.rigidFactor" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="shaft.rigidFactor" valueReference="17" description="Stiffness multiplier of the rigid-shaft model" causality="parameter" variability="fixed" min="1.0" start="1000.0"/>
    <Float64 name="shaft.input.length" valueReference="18" description="input shaft length" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.24"/>
    <Float64 name="shaft.input.radius" valueReference="19" description="input shaft radius" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0125"/>
    <Int32 name="shaft.input.elements" valueReference="20" description="Number of equal finite elements of the input shaft" causality="parameter" variability="fixed" min="1" max="200" start="12"/>
    <Int32 name="shaft.input.bearingNode[1]" valueReference="21" description="Local 1-based node of the first bearing of the input shaft" causality="parameter" variability="fixed" min="1" start="1"/>
    <Int32 name="shaft.input.bearingNode[2]" valueReference="22" description="Local 1-based node of the second bearing of the input shaft" causality="parameter" variability="fixed" min="1" start="13"/>
    <Float64 name="shaft.intermediate.length" valueReference="23" description="intermediate shaft length" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.16"/>
    <Float64 name="shaft.intermediate.radius" valueReference="24" description="intermediate shaft radius" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0125"/>
    <Int32 name="shaft.intermediate.elements" valueReference="25" description="Number of equal finite elements of the intermediate shaft" causality="parameter" variability="fixed" min="1" max="200" start="8"/>
    <Int32 name="shaft.intermediate.bearingNode[1]" valueReference="26" description="Local 1-based node of the first bearing of the intermediate shaft" causality="parameter" variability="fixed" min="1" start="1"/>
    <Int32 name="shaft.intermediate.bearingNode[2]" valueReference="27" description="Local 1-based node of the second bearing of the intermediate shaft" causality="parameter" variability="fixed" min="1" start="9"/>
    <Float64 name="shaft.output.length" valueReference="28" description="output shaft length" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.18"/>
    <Float64 name="shaft.output.radius" valueReference="29" description="output shaft radius" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0125"/>
    <Int32 name="shaft.output.elements" valueReference="30" description="Number of equal finite elements of the output shaft" causality="parameter" variability="fixed" min="1" max="200" start="9"/>
    <Int32 name="shaft.output.bearingNode[1]" valueReference="31" description="Local 1-based node of the first bearing of the output shaft" causality="parameter" variability="fixed" min="1" start="1"/>
    <Int32 name="shaft.output.bearingNode[2]" valueReference="32" description="Local 1-based node of the second bearing of the output shaft" causality="parameter" variability="fixed" min="1" start="10"/>
    <Float64 name="gear.module" valueReference="33" description="Gear module" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0015"/>
    <Float64 name="gear.pressureAngle" valueReference="34" description="Pressure angle" causality="parameter" variability="fixed" unit="deg" min="0.0" max="45.0" start="20.0"/>
    <Float64 name="gear.faceWidth" valueReference="35" description="Face width" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.012"/>
    <Float64 name="gear.addendumCoefficient" valueReference="36" description="Addendum coefficient h_a*" causality="parameter" variability="fixed" min="0.0" start="1.0"/>
    <Float64 name="gear.dedendumCoefficient" valueReference="37" description="Dedendum coefficient h_f*" causality="parameter" variability="fixed" min="0.0" start="1.25"/>
    <Float64 name="gear.rootFilletCoefficient" valueReference="38" description="Root fillet radius coefficient rho_f* of the basic rack" causality="parameter" variability="fixed" min="0.0" start="0.38"/>
    <Float64 name="gear.youngsModulus" valueReference="39" description="Young&apos;s modulus of the gears (potential-energy mesh stiffness)" causality="parameter" variability="fixed" unit="Pa" min="0.0" start="210000000000.0"/>
    <Float64 name="gear.poissonRatio" valueReference="40" description="Poisson&apos;s ratio of the gears (potential-energy mesh stiffness)" causality="parameter" variability="fixed" min="0.0" max="0.5" start="0.3"/>
    <Int32 name="gear.pinion1.teeth" valueReference="41" description="Number of teeth of the first-stage pinion (input shaft)" causality="parameter" variability="fixed" min="5" start="36"/>
    <Float64 name="gear.pinion1.mass" valueReference="42" description="Mass of the first-stage pinion (input shaft)" causality="parameter" variability="fixed" unit="kg" min="0.0" start="0.16"/>
    <Float64 name="gear.pinion1.polarInertia" valueReference="43" description="Polar moment of inertia of the first-stage pinion (input shaft)" causality="parameter" variability="fixed" unit="kg.m2" min="0.0" start="0.0002"/>
    <Float64 name="gear.pinion1.diametralInertia" valueReference="44" description="Diametral moment of inertia of the first-stage pinion (input shaft) (Timoshenko shafts only)" causality="parameter" variability="fixed" unit="kg.m2" min="0.0" start="0.0001"/>
    <Int32 name="gear.pinion1.node" valueReference="45" description="Local 1-based node of the first-stage pinion (input shaft) on its shaft" causality="parameter" variability="fixed" min="1" start="7"/>
    <Int32 name="gear.gear1.teeth" valueReference="46" description="Number of teeth of the first-stage gear (intermediate shaft)" causality="parameter" variability="fixed" min="5" start="90"/>
    <Float64 name="gear.gear1.mass" valueReference="47" description="Mass of the first-stage gear (intermediate shaft)" causality="parameter" variability="fixed" unit="kg" min="0.0" start="1.3"/>
    <Float64 name="gear.gear1.polarInertia" valueReference="48" description="Polar moment of inertia of the first-stage gear (intermediate shaft)" causality="parameter" variability="fixed" unit="kg.m2" min="0.0" start="0.00304"/>
    <Float64 name="gear.gear1.diametralInertia" valueReference="49" description="Diametral moment of inertia of the first-stage gear (intermediate shaft) (Timoshenko shafts only)" causality="parameter" variability="fixed" unit="kg.m2" min="0.0" start="0.00152"/>
    <Int32 name="gear.gear1.node" valueReference="50" description="Local 1-based node of the first-stage gear (intermediate shaft) on its shaft" causality="parameter" variability="fixed" min="1" start="3"/>
    <Int32 name="gear.pinion2.teeth" valueReference="51" description="Number of teeth of the second-stage pinion (intermediate shaft)" causality="parameter" variability="fixed" min="5" start="29"/>
    <Float64 name="gear.pinion2.mass" valueReference="52" description="Mass of the second-stage pinion (intermediate shaft)" causality="parameter" variability="fixed" unit="kg" min="0.0" start="0.09"/>
    <Float64 name="gear.pinion2.polarInertia" valueReference="53" description="Polar moment of inertia of the second-stage pinion (intermediate shaft)" causality="parameter" variability="fixed" unit="kg.m2" min="0.0" start="0.0001"/>
    <Float64 name="gear.pinion2.diametralInertia" valueReference="54" description="Diametral moment of inertia of the second-stage pinion (intermediate shaft) (Timoshenko shafts only)" causality="parameter" variability="fixed" unit="kg.m2" min="0.0" start="5e-5"/>
    <Int32 name="gear.pinion2.node" valueReference="55" description="Local 1-based node of the second-stage pinion (intermediate shaft) on its shaft" causality="parameter" variability="fixed" min="1" start="7"/>
    <Int32 name="gear.gear2.teeth" valueReference="56" description="Number of teeth of the second-stage gear (output shaft)" causality="parameter" variability="fixed" min="5" start="100"/>
    <Float64 name="gear.gear2.mass" valueReference="57" description="Mass of the second-stage gear (output shaft)" causality="parameter" variability="fixed" unit="kg" min="0.0" start="1.6"/>
    <Float64 name="gear.gear2.polarInertia" valueReference="58" description="Polar moment of inertia of the second-stage gear (output shaft)" causality="parameter" variability="fixed" unit="kg.m2" min="0.0" start="0.00871"/>
    <Float64 name="gear.gear2.diametralInertia" valueReference="59" description="Diametral moment of inertia of the second-stage gear (output shaft) (Timoshenko shafts only)" causality="parameter" variability="fixed" unit="kg.m2" min="0.0" start="0.004355"/>
    <Int32 name="gear.gear2.node" valueReference="60" description="Local 1-based node of the second-stage gear (output shaft) on its shaft" causality="parameter" variability="fixed" min="1" start="7"/>
    <Float64 name="mesh.phaseAngle" valueReference="61" description="Two-stage phase angle beta between the stage centre lines" causality="parameter" variability="fixed" unit="deg" min="54.0" max="306.0" start="180.0"/>
    <String name="stage1.mesh.model" valueReference="62" description="Mesh stiffness model of stage 1: constant, rectangular, iso6336, potential_energy, table or ltca (loaded tooth contact analysis with the relief and errors of the stage&apos;s gears)" causality="parameter" variability="fixed">
      <Start value="rectangular"/>
    </String>
    <Float64 name="stage1.mesh.stiffness" valueReference="63" description="Mean mesh stiffness of stage 1 (constant and rectangular models)" causality="parameter" variability="fixed" unit="N/m" min="0.0" start="240000000.0"/>
    <Float64 name="stage1.mesh.stiffnessRatio" valueReference="64" description="Double-contact / single-contact stiffness ratio of stage 1 (rectangular model)" causality="parameter" variability="fixed" min="1.0" start="1.8"/>
    <Float64 name="stage1.mesh.contactRatio" valueReference="65" description="Contact ratio of stage 1; 0 = from the gear geometry" causality="parameter" variability="fixed" min="0.0" start="0.0"/>
    <String name="stage1.mesh.tableFile" valueReference="66" description="CSV file of the table mesh stiffness model of stage 1 (relative paths: in the FMU&apos;s resources)" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Float64 name="stage1.mesh.phase" valueReference="67" description="Mesh phase of stage 1: position in the mesh cycle at zero pinion angle (fraction of a cycle)" causality="parameter" variability="fixed" start="0.0"/>
    <Float64 name="stage1.mesh.dampingRatio" valueReference="68" description="Mesh damping ratio of stage 1 (torsional mesh mode of the pair); 0 = none; tunable" causality="parameter" variability="tunable" min="0.0" max="1.0" start="0.0"/>
    <Float64 name="stage1.te.amplitude[1]" valueReference="69" description="Transmission error amplitude of the first mesh harmonic, stage 1; tunable" causality="parameter" variability="tunable" unit="m" min="0.0" start="2e-6"/>
    <Float64 name="stage1.te.amplitude[2]" valueReference="70" description="Transmission error amplitude of the second mesh harmonic, stage 1; tunable" causality="parameter" variability="tunable" unit="m" min="0.0" start="0.0"/>
    <Float64 name="stage1.te.amplitude[3]" valueReference="71" description="Transmission error amplitude of the third mesh harmonic, stage 1; tunable" causality="parameter" variability="tunable" unit="m" min="0.0" start="0.0"/>
    <Float64 name="stage1.te.phase[1]" valueReference="72" description="Transmission error phase of the first mesh harmonic, stage 1; tunable" causality="parameter" variability="tunable" unit="deg" start="0.0"/>
    <Float64 name="stage1.te.phase[2]" valueReference="73" description="Transmission error phase of the second mesh harmonic, stage 1; tunable" causality="parameter" variability="tunable" unit="deg" start="0.0"/>
    <Float64 name="stage1.te.phase[3]" valueReference="74" description="Transmission error phase of the third mesh harmonic, stage 1; tunable" causality="parameter" variability="tunable" unit="deg" start="0.0"/>
    <String name="stage1.mesh.contact" valueReference="75" description="Tooth contact of stage 1: backlash (drive flank, free flight inside the backlash, back flank beyond it), single_flank (the teeth separate, no back flank) or linear (the linear spring that also pulls)" causality="parameter" variability="fixed">
      <Start value="backlash"/>
    </String>
    <Float64 name="stage1.mesh.backlash" valueReference="76" description="Normal backlash of stage 1 along the line of action (default: the ISO/TR 10064-2 minimum for these gears; j_n = j_t cos(alpha) from a circumferential backlash j_t); tunable" causality="parameter" variability="tunable" unit="m" min="0.0" start="0.0001015"/>
    <Float64 name="stage1.mesh.backFlankStiffnessRatio" valueReference="77" description="Back-flank over drive-flank mesh stiffness of stage 1 (1 = symmetric teeth)" causality="parameter" variability="fixed" min="0.0" start="1.0"/>
    <String name="stage2.mesh.model" valueReference="78" description="Mesh stiffness model of stage 2: constant, rectangular, iso6336, potential_energy, table or ltca (loaded tooth contact analysis with the relief and errors of the stage&apos;s gears)" causality="parameter" variability="fixed">
      <Start value="rectangular"/>
    </String>
    <Float64 name="stage2.mesh.stiffness" valueReference="79" description="Mean mesh stiffness of stage 2 (constant and rectangular models)" causality="parameter" variability="fixed" unit="N/m" min="0.0" start="240000000.0"/>
    <Float64 name="stage2.mesh.stiffnessRatio" valueReference="80" description="Double-contact / single-contact stiffness ratio of stage 2 (rectangular model)" causality="parameter" variability="fixed" min="1.0" start="1.8"/>
    <Float64 name="stage2.mesh.contactRatio" valueReference="81" description="Contact ratio of stage 2; 0 = from the gear geometry" causality="parameter" variability="fixed" min="0.0" start="0.0"/>
    <String name="stage2.mesh.tableFile" valueReference="82" description="CSV file of the table mesh stiffness model of stage 2 (relative paths: in the FMU&apos;s resources)" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Float64 name="stage2.mesh.phase" valueReference="83" description="Mesh phase of stage 2: position in the mesh cycle at zero pinion angle (fraction of a cycle)" causality="parameter" variability="fixed" start="0.0"/>
    <Float64 name="stage2.mesh.dampingRatio" valueReference="84" description="Mesh damping ratio of stage 2 (torsional mesh mode of the pair); 0 = none; tunable" causality="parameter" variability="tunable" min="0.0" max="1.0" start="0.0"/>
    <Float64 name="stage2.te.amplitude[1]" valueReference="85" description="Transmission error amplitude of the first mesh harmonic, stage 2; tunable" causality="parameter" variability="tunable" unit="m" min="0.0" start="2e-6"/>
    <Float64 name="stage2.te.amplitude[2]" valueReference="86" description="Transmission error amplitude of the second mesh harmonic, stage 2; tunable" causality="parameter" variability="tunable" unit="m" min="0.0" start="0.0"/>
    <Float64 name="stage2.te.amplitude[3]" valueReference="87" description="Transmission error amplitude of the third mesh harmonic, stage 2; tunable" causality="parameter" variability="tunable" unit="m" min="0.0" start="0.0"/>
    <Float64 name="stage2.te.phase[1]" valueReference="88" description="Transmission error phase of the first mesh harmonic, stage 2; tunable" causality="parameter" variability="tunable" unit="deg" start="0.0"/>
    <Float64 name="stage2.te.phase[2]" valueReference="89" description="Transmission error phase of the second mesh harmonic, stage 2; tunable" causality="parameter" variability="tunable" unit="deg" start="0.0"/>
    <Float64 name="stage2.te.phase[3]" valueReference="90" description="Transmission error phase of the third mesh harmonic, stage 2; tunable" causality="parameter" variability="tunable" unit="deg" start="0.0"/>
    <String name="stage2.mesh.contact" valueReference="91" description="Tooth contact of stage 2: backlash (drive flank, free flight inside the backlash, back flank beyond it), single_flank (the teeth separate, no back flank) or linear (the linear spring that also pulls)" causality="parameter" variability="fixed">
      <Start value="backlash"/>
    </String>
    <Float64 name="stage2.mesh.backlash" valueReference="92" description="Normal backlash of stage 2 along the line of action (default: the ISO/TR 10064-2 minimum for these gears; j_n = j_t cos(alpha) from a circumferential backlash j_t); tunable" causality="parameter" variability="tunable" unit="m" min="0.0" start="0.00010224999999999998"/>
    <Float64 name="stage2.mesh.backFlankStiffnessRatio" valueReference="93" description="Back-flank over drive-flank mesh stiffness of stage 2 (1 = symmetric teeth)" causality="parameter" variability="fixed" min="0.0" start="1.0"/>
    <Float64 name="bearing.stiffness" valueReference="94" description="Static radial stiffness of each ball bearing" causality="parameter" variability="fixed" unit="N/m" min="0.0" start="858000000.0"/>
    <Float64 name="bearing.fluctuation" valueReference="95" description="Bearing stiffness fluctuation amplitude (ball passage), below bearing.stiffness; tunable" causality="parameter" variability="tunable" unit="N/m" min="0.0" start="37000000.0"/>
    <Int32 name="bearing.balls" valueReference="96" description="Number of balls per bearing" causality="parameter" variability="fixed" min="1" start="8"/>
    <Float64 name="bearing.ballDiameter" valueReference="97" description="Ball diameter" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0087"/>
    <Float64 name="bearing.pitchDiameter" valueReference="98" description="Pitch diameter" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.03765"/>
    <Float64 name="bearing.phase" valueReference="99" description="Initial phase of the bearing stiffness fluctuation" causality="parameter" variability="fixed" unit="deg" start="0.0"/>
    <String name="damping.mode" valueReference="100" description="Rayleigh damping given as coefficients (damping.alpha, damping.beta) or ratios (two frequency / ratio pairs)" causality="parameter" variability="fixed">
      <Start value="ratios"/>
    </String>
    <Float64 name="damping.alpha" valueReference="101" description="Rayleigh alpha (mode coefficients); tunable (a change refactorises once)" causality="parameter" variability="tunable" unit="1/s" min="0.0" start="0.0"/>
    <Float64 name="damping.beta" valueReference="102" description="Rayleigh beta (mode coefficients); tunable (a change refactorises once)" causality="parameter" variability="tunable" unit="s" min="0.0" start="0.0"/>
    <Float64 name="damping.f1" valueReference="103" description="First frequency (mode ratios); tunable" causality="parameter" variability="tunable" unit="Hz" min="0.0" start="100.0"/>
    <Float64 name="damping.zeta1" valueReference="104" description="Damping ratio at damping.f1 (mode ratios); tunable" causality="parameter" variability="tunable" min="0.0" max="1.0" start="0.02"/>
    <Float64 name="damping.f2" valueReference="105" description="Second frequency (mode ratios); tunable" causality="parameter" variability="tunable" unit="Hz" min="0.0" start="5000.0"/>
    <Float64 name="damping.zeta2" valueReference="106" description="Damping ratio at damping.f2 (mode ratios); tunable" causality="parameter" variability="tunable" min="0.0" max="1.0" start="0.02"/>
    <Float64 name="stage1.meshForce" valueReference="107" description="Dynamic mesh force of stage 1 along its line of action (positive = compressive)" causality="output" variability="continuous" unit="N"/>
    <Float64 name="stage1.transmissionError" valueReference="108" description="Dynamic transmission error of stage 1 (mesh deflection along the line of action)" causality="output" variability="continuous" unit="m"/>
    <Float64 name="stage1.meshStiffness" valueReference="109" description="Current mesh stiffness of stage 1" causality="output" variability="continuous" unit="N/m" min="0.0"/>
    <Float64 name="stage2.meshForce" valueReference="110" description="Dynamic mesh force of stage 2 along its line of action (positive = compressive)" causality="output" variability="continuous" unit="N"/>
    <Float64 name="stage2.transmissionError" valueReference="111" description="Dynamic transmission error of stage 2 (mesh deflection along the line of action)" causality="output" variability="continuous" unit="m"/>
    <Float64 name="stage2.meshStiffness" valueReference="112" description="Current mesh stiffness of stage 2" causality="output" variability="continuous" unit="N/m" min="0.0"/>
    <Float64 name="bearing[1].force.y" valueReference="113" description="Force of bearing 1 on its shaft, y (v) component" causality="output" variability="continuous" unit="N"/>
    <Float64 name="bearing[1].force.z" valueReference="114" description="Force of bearing 1 on its shaft, z (w) component" causality="output" variability="continuous" unit="N"/>
    <Float64 name="bearing[1].acceleration.y" valueReference="115" description="Acceleration of the shaft node at bearing 1, y (v) component" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="bearing[1].acceleration.z" valueReference="116" description="Acceleration of the shaft node at bearing 1, z (w) component" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="bearing[2].force.y" valueReference="117" description="Force of bearing 2 on its shaft, y (v) component" causality="output" variability="continuous" unit="N"/>
    <Float64 name="bearing[2].force.z" valueReference="118" description="Force of bearing 2 on its shaft, z (w) component" causality="output" variability="continuous" unit="N"/>
    <Float64 name="bearing[2].acceleration.y" valueReference="119" description="Acceleration of the shaft node at bearing 2, y (v) component" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="bearing[2].acceleration.z" valueReference="120" description="Acceleration of the shaft node at bearing 2, z (w) component" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="bearing[3].force.y" valueReference="121" description="Force of bearing 3 on its shaft, y (v) component" causality="output" variability="continuous" unit="N"/>
    <Float64 name="bearing[3].force.z" valueReference="122" description="Force of bearing 3 on its shaft, z (w) component" causality="output" variability="continuous" unit="N"/>
    <Float64 name="bearing[3].acceleration.y" valueReference="123" description="Acceleration of the shaft node at bearing 3, y (v) component" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="bearing[3].acceleration.z" valueReference="124" description="Acceleration of the shaft node at bearing 3, z (w) component" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="bearing[4].force.y" valueReference="125" description="Force of bearing 4 on its shaft, y (v) component" causality="output" variability="continuous" unit="N"/>
    <Float64 name="bearing[4].force.z" valueReference="126" description="Force of bearing 4 on its shaft, z (w) component" causality="output" variability="continuous" unit="N"/>
    <Float64 name="bearing[4].acceleration.y" valueReference="127" description="Acceleration of the shaft node at bearing 4, y (v) component" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="bearing[4].acceleration.z" valueReference="128" description="Acceleration of the shaft node at bearing 4, z (w) component" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="bearing[5].force.y" valueReference="129" description="Force of bearing 5 on its shaft, y (v) component" causality="output" variability="continuous" unit="N"/>
    <Float64 name="bearing[5].force.z" valueReference="130" description="Force of bearing 5 on its shaft, z (w) component" causality="output" variability="continuous" unit="N"/>
    <Float64 name="bearing[5].acceleration.y" valueReference="131" description="Acceleration of the shaft node at bearing 5, y (v) component" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="bearing[5].acceleration.z" valueReference="132" description="Acceleration of the shaft node at bearing 5, z (w) component" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="bearing[6].force.y" valueReference="133" description="Force of bearing 6 on its shaft, y (v) component" causality="output" variability="continuous" unit="N"/>
    <Float64 name="bearing[6].force.z" valueReference="134" description="Force of bearing 6 on its shaft, z (w) component" causality="output" variability="continuous" unit="N"/>
    <Float64 name="bearing[6].acceleration.y" valueReference="135" description="Acceleration of the shaft node at bearing 6, y (v) component" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="bearing[6].acceleration.z" valueReference="136" description="Acceleration of the shaft node at bearing 6, z (w) component" causality="output" variability="continuous" unit="m/s2"/>
    <Float64 name="shaft.input.speed" valueReference="137" description="Rotational speed of the input shaft (magnitude sense of the drive)" causality="output" variability="continuous" unit="rad/s" displayUnit="rpm"/>
    <Float64 name="shaft.input.angle" valueReference="138" description="Rotation angle of the input shaft since the start" causality="output" variability="continuous" unit="rad"/>
    <Float64 name="shaft.intermediate.speed" valueReference="139" description="Rotational speed of the intermediate shaft (magnitude sense of the drive)" causality="output" variability="continuous" unit="rad/s" displayUnit="rpm"/>
    <Float64 name="shaft.intermediate.angle" valueReference="140" description="Rotation angle of the intermediate shaft since the start" causality="output" variability="continuous" unit="rad"/>
    <Float64 name="shaft.output.speed" valueReference="141" description="Rotational speed of the output shaft (magnitude sense of the drive)" causality="output" variability="continuous" unit="rad/s" displayUnit="rpm"/>
    <Float64 name="shaft.output.angle" valueReference="142" description="Rotation angle of the output shaft since the start" causality="output" variability="continuous" unit="rad"/>
    <Float64 name="drive.inputTorque" valueReference="143" description="Torque at the input end: in speed drive the torque needed to hold the prescribed speed, in torque drive the applied input torque" causality="output" variability="continuous" unit="N.m"/>
    <Boolean name="mesh.contactLoss" valueReference="144" description="True when the drive flanks of either stage are apart (free flight or back-flank contact) at the end of the last step, or the linear contact model&apos;s force is negative" causality="output" variability="discrete"/>
    <Float64 name="energy.input" valueReference="145" description="Work of input.torque on the input end since the start (torque drive; 0 in speed drive)" causality="output" variability="continuous" unit="J"/>
    <Float64 name="energy.output" valueReference="146" description="Work delivered against output.loadTorque at the output end since the start (torque drive)" causality="output" variability="continuous" unit="J"/>
    <Float64 name="energy.damping" valueReference="147" description="Energy dissipated by Rayleigh and mesh damping since the start (torque drive)" causality="output" variability="continuous" unit="J"/>
    <Float64 name="energy.excitation" valueReference="148" description="Work of the internal excitation (transmission-error forces, time-varying mesh and bearing stiffness) since the start (torque drive)" causality="output" variability="continuous" unit="J"/>
    <Float64 name="energy.kinetic" valueReference="149" description="Kinetic energy now, rigid rotation and boundary inertias included (torque drive)" causality="output" variability="continuous" unit="J"/>
    <Float64 name="energy.potential" valueReference="150" description="Strain energy of shafts, meshes and bearings now (torque drive); input - output - damping + excitation = change of kinetic + potential" causality="output" variability="continuous" unit="J"/>
    <Float64 name="power.input" valueReference="151" description="Input power: input.torque times the input-end speed (torque drive)" causality="output" variability="continuous" unit="W"/>
    <Float64 name="power.output" valueReference="152" description="Output power: output.loadTorque times the output-end speed (torque drive)" causality="output" variability="continuous" unit="W"/>
    <Float64 name="stage1.meshForceStepMax" valueReference="153" description="Largest stage-1 mesh force over the internal steps of the last communication step" causality="output" variability="continuous" unit="N"/>
    <Float64 name="stage1.meshForceStepMean" valueReference="154" description="Time mean of the stage-1 mesh force over the last communication step (trapezoidal over the internal steps)" causality="output" variability="continuous" unit="N"/>
    <Float64 name="stage2.meshForceStepMax" valueReference="155" description="Largest stage-2 mesh force over the internal steps of the last communication step" causality="output" variability="continuous" unit="N"/>
    <Float64 name="stage2.meshForceStepMean" valueReference="156" description="Time mean of the stage-2 mesh force over the last communication step (trapezoidal over the internal steps)" causality="output" variability="continuous" unit="N"/>
    <Int32 name="stage1.contactState" valueReference="157" description="Contact state of stage 1 at the end of the last step: 1 drive flanks, 0 free flight inside the backlash, -1 back flanks" causality="output" variability="discrete"/>
    <Int32 name="stage1.impacts" valueReference="158" description="Tooth impacts of stage 1 since the start (drive-flank contact made again after a separation, and back-flank hits)" causality="output" variability="discrete"/>
    <Float64 name="stage1.separationFraction" valueReference="159" description="Fraction of the last communication step that stage 1 spent without drive-flank contact" causality="output" variability="continuous" unit="1"/>
    <Int32 name="stage2.contactState" valueReference="160" description="Contact state of stage 2 at the end of the last step: 1 drive flanks, 0 free flight inside the backlash, -1 back flanks" causality="output" variability="discrete"/>
    <Int32 name="stage2.impacts" valueReference="161" description="Tooth impacts of stage 2 since the start (drive-flank contact made again after a separation, and back-flank hits)" causality="output" variability="discrete"/>
    <Float64 name="stage2.separationFraction" valueReference="162" description="Fraction of the last communication step that stage 2 spent without drive-flank contact" causality="output" variability="continuous" unit="1"/>
    <Boolean name="energy.accounting" valueReference="163" description="Energy accounting of the torque drive (outputs energy.* and power.*; they stay 0 when false): about +34 % time per step" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="gear.pinion1.tipRelief.amount" valueReference="164" description="Tip relief of the first-stage pinion: material removed at the tip, normal to the profile (m; 0 = none; mesh model ltca)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.pinion1.tipRelief.startRollAngle" valueReference="165" description="Tip relief of the first-stage pinion: roll angle where it starts (rad; 0 = not given; give at most one start, none = long relief to the point of single tooth contact)" causality="parameter" variability="fixed" unit="rad" min="0.0" start="0.0"/>
    <Float64 name="gear.pinion1.tipRelief.startDiameter" valueReference="166" description="Tip relief of the first-stage pinion: diameter where it starts (m; 0 = not given)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.pinion1.tipRelief.startLength" valueReference="167" description="Tip relief of the first-stage pinion: its length along the path of contact (m; 0 = not given)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <String name="gear.pinion1.tipRelief.shape" valueReference="168" description="Tip relief of the first-stage pinion: linear or parabolic" causality="parameter" variability="fixed">
      <Start value="linear"/>
    </String>
    <Float64 name="gear.pinion1.rootRelief.amount" valueReference="169" description="Root relief of the first-stage pinion: material removed at the start of the active profile, normal to the profile (m; 0 = none; mesh model ltca)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.pinion1.rootRelief.startRollAngle" valueReference="170" description="Root relief of the first-stage pinion: roll angle where it starts (rad; 0 = not given; give at most one start, none = long relief to the point of single tooth contact)" causality="parameter" variability="fixed" unit="rad" min="0.0" start="0.0"/>
    <Float64 name="gear.pinion1.rootRelief.startDiameter" valueReference="171" description="Root relief of the first-stage pinion: diameter where it starts (m; 0 = not given)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.pinion1.rootRelief.startLength" valueReference="172" description="Root relief of the first-stage pinion: its length along the path of contact (m; 0 = not given)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <String name="gear.pinion1.rootRelief.shape" valueReference="173" description="Root relief of the first-stage pinion: linear or parabolic" causality="parameter" variability="fixed">
      <Start value="linear"/>
    </String>
    <Int32 name="gear.pinion1.pitchError.grade" valueReference="174" description="Random single pitch errors of the first-stage pinion within this ISO 1328-1 accuracy grade (1 to 12; 0 = none; mesh model ltca)" causality="parameter" variability="fixed" start="0"/>
    <Int32 name="gear.pinion1.pitchError.seed" valueReference="175" description="Seed of the random pitch errors of the first-stage pinion" causality="parameter" variability="fixed" min="0" start="0"/>
    <Float64 name="gear.pinion1.runout.amount" valueReference="176" description="Runout of the first-stage pinion: eccentricity of its tooth ring along the line of action, once per revolution (m; mesh model ltca)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.pinion1.runout.phase" valueReference="177" description="Phase of the runout of the first-stage pinion at zero pinion angle (rad)" causality="parameter" variability="fixed" unit="rad" start="0.0"/>
    <Float64 name="gear.pinion1.profileSlopeError" valueReference="178" description="Profile slope error of the first-stage pinion over the active profile (m; positive = proud at the tip; mesh model ltca)" causality="parameter" variability="fixed" unit="m" start="0.0"/>
    <Float64 name="gear.gear1.tipRelief.amount" valueReference="179" description="Tip relief of the first-stage gear: material removed at the tip, normal to the profile (m; 0 = none; mesh model ltca)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.gear1.tipRelief.startRollAngle" valueReference="180" description="Tip relief of the first-stage gear: roll angle where it starts (rad; 0 = not given; give at most one start, none = long relief to the point of single tooth contact)" causality="parameter" variability="fixed" unit="rad" min="0.0" start="0.0"/>
    <Float64 name="gear.gear1.tipRelief.startDiameter" valueReference="181" description="Tip relief of the first-stage gear: diameter where it starts (m; 0 = not given)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.gear1.tipRelief.startLength" valueReference="182" description="Tip relief of the first-stage gear: its length along the path of contact (m; 0 = not given)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <String name="gear.gear1.tipRelief.shape" valueReference="183" description="Tip relief of the first-stage gear: linear or parabolic" causality="parameter" variability="fixed">
      <Start value="linear"/>
    </String>
    <Float64 name="gear.gear1.rootRelief.amount" valueReference="184" description="Root relief of the first-stage gear: material removed at the start of the active profile, normal to the profile (m; 0 = none; mesh model ltca)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.gear1.rootRelief.startRollAngle" valueReference="185" description="Root relief of the first-stage gear: roll angle where it starts (rad; 0 = not given; give at most one start, none = long relief to the point of single tooth contact)" causality="parameter" variability="fixed" unit="rad" min="0.0" start="0.0"/>
    <Float64 name="gear.gear1.rootRelief.startDiameter" valueReference="186" description="Root relief of the first-stage gear: diameter where it starts (m; 0 = not given)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.gear1.rootRelief.startLength" valueReference="187" description="Root relief of the first-stage gear: its length along the path of contact (m; 0 = not given)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <String name="gear.gear1.rootRelief.shape" valueReference="188" description="Root relief of the first-stage gear: linear or parabolic" causality="parameter" variability="fixed">
      <Start value="linear"/>
    </String>
    <Int32 name="gear.gear1.pitchError.grade" valueReference="189" description="Random single pitch errors of the first-stage gear within this ISO 1328-1 accuracy grade (1 to 12; 0 = none; mesh model ltca)" causality="parameter" variability="fixed" start="0"/>
    <Int32 name="gear.gear1.pitchError.seed" valueReference="190" description="Seed of the random pitch errors of the first-stage gear" causality="parameter" variability="fixed" min="0" start="0"/>
    <Float64 name="gear.gear1.runout.amount" valueReference="191" description="Runout of the first-stage gear: eccentricity of its tooth ring along the line of action, once per revolution (m; mesh model ltca)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.gear1.runout.phase" valueReference="192" description="Phase of the runout of the first-stage gear at zero pinion angle (rad)" causality="parameter" variability="fixed" unit="rad" start="0.0"/>
    <Float64 name="gear.gear1.profileSlopeError" valueReference="193" description="Profile slope error of the first-stage gear over the active profile (m; positive = proud at the tip; mesh model ltca)" causality="parameter" variability="fixed" unit="m" start="0.0"/>
    <Float64 name="gear.pinion2.tipRelief.amount" valueReference="194" description="Tip relief of the second-stage pinion: material removed at the tip, normal to the profile (m; 0 = none; mesh model ltca)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.pinion2.tipRelief.startRollAngle" valueReference="195" description="Tip relief of the second-stage pinion: roll angle where it starts (rad; 0 = not given; give at most one start, none = long relief to the point of single tooth contact)" causality="parameter" variability="fixed" unit="rad" min="0.0" start="0.0"/>
    <Float64 name="gear.pinion2.tipRelief.startDiameter" valueReference="196" description="Tip relief of the second-stage pinion: diameter where it starts (m; 0 = not given)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.pinion2.tipRelief.startLength" valueReference="197" description="Tip relief of the second-stage pinion: its length along the path of contact (m; 0 = not given)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <String name="gear.pinion2.tipRelief.shape" valueReference="198" description="Tip relief of the second-stage pinion: linear or parabolic" causality="parameter" variability="fixed">
      <Start value="linear"/>
    </String>
    <Float64 name="gear.pinion2.rootRelief.amount" valueReference="199" description="Root relief of the second-stage pinion: material removed at the start of the active profile, normal to the profile (m; 0 = none; mesh model ltca)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.pinion2.rootRelief.startRollAngle" valueReference="200" description="Root relief of the second-stage pinion: roll angle where it starts (rad; 0 = not given; give at most one start, none = long relief to the point of single tooth contact)" causality="parameter" variability="fixed" unit="rad" min="0.0" start="0.0"/>
    <Float64 name="gear.pinion2.rootRelief.startDiameter" valueReference="201" description="Root relief of the second-stage pinion: diameter where it starts (m; 0 = not given)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.pinion2.rootRelief.startLength" valueReference="202" description="Root relief of the second-stage pinion: its length along the path of contact (m; 0 = not given)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <String name="gear.pinion2.rootRelief.shape" valueReference="203" description="Root relief of the second-stage pinion: linear or parabolic" causality="parameter" variability="fixed">
      <Start value="linear"/>
    </String>
    <Int32 name="gear.pinion2.pitchError.grade" valueReference="204" description="Random single pitch errors of the second-stage pinion within this ISO 1328-1 accuracy grade (1 to 12; 0 = none; mesh model ltca)" causality="parameter" variability="fixed" start="0"/>
    <Int32 name="gear.pinion2.pitchError.seed" valueReference="205" description="Seed of the random pitch errors of the second-stage pinion" causality="parameter" variability="fixed" min="0" start="0"/>
    <Float64 name="gear.pinion2.runout.amount" valueReference="206" description="Runout of the second-stage pinion: eccentricity of its tooth ring along the line of action, once per revolution (m; mesh model ltca)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.pinion2.runout.phase" valueReference="207" description="Phase of the runout of the second-stage pinion at zero pinion angle (rad)" causality="parameter" variability="fixed" unit="rad" start="0.0"/>
    <Float64 name="gear.pinion2.profileSlopeError" valueReference="208" description="Profile slope error of the second-stage pinion over the active profile (m; positive = proud at the tip; mesh model ltca)" causality="parameter" variability="fixed" unit="m" start="0.0"/>
    <Float64 name="gear.gear2.tipRelief.amount" valueReference="209" description="Tip relief of the second-stage gear: material removed at the tip, normal to the profile (m; 0 = none; mesh model ltca)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.gear2.tipRelief.startRollAngle" valueReference="210" description="Tip relief of the second-stage gear: roll angle where it starts (rad; 0 = not given; give at most one start, none = long relief to the point of single tooth contact)" causality="parameter" variability="fixed" unit="rad" min="0.0" start="0.0"/>
    <Float64 name="gear.gear2.tipRelief.startDiameter" valueReference="211" description="Tip relief of the second-stage gear: diameter where it starts (m; 0 = not given)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.gear2.tipRelief.startLength" valueReference="212" description="Tip relief of the second-stage gear: its length along the path of contact (m; 0 = not given)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <String name="gear.gear2.tipRelief.shape" valueReference="213" description="Tip relief of the second-stage gear: linear or parabolic" causality="parameter" variability="fixed">
      <Start value="linear"/>
    </String>
    <Float64 name="gear.gear2.rootRelief.amount" valueReference="214" description="Root relief of the second-stage gear: material removed at the start of the active profile, normal to the profile (m; 0 = none; mesh model ltca)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.gear2.rootRelief.startRollAngle" valueReference="215" description="Root relief of the second-stage gear: roll angle where it starts (rad; 0 = not given; give at most one start, none = long relief to the point of single tooth contact)" causality="parameter" variability="fixed" unit="rad" min="0.0" start="0.0"/>
    <Float64 name="gear.gear2.rootRelief.startDiameter" valueReference="216" description="Root relief of the second-stage gear: diameter where it starts (m; 0 = not given)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.gear2.rootRelief.startLength" valueReference="217" description="Root relief of the second-stage gear: its length along the path of contact (m; 0 = not given)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <String name="gear.gear2.rootRelief.shape" valueReference="218" description="Root relief of the second-stage gear: linear or parabolic" causality="parameter" variability="fixed">
      <Start value="linear"/>
    </String>
    <Int32 name="gear.gear2.pitchError.grade" valueReference="219" description="Random single pitch errors of the second-stage gear within this ISO 1328-1 accuracy grade (1 to 12; 0 = none; mesh model ltca)" causality="parameter" variability="fixed" start="0"/>
    <Int32 name="gear.gear2.pitchError.seed" valueReference="220" description="Seed of the random pitch errors of the second-stage gear" causality="parameter" variability="fixed" min="0" start="0"/>
    <Float64 name="gear.gear2.runout.amount" valueReference="221" description="Runout of the second-stage gear: eccentricity of its tooth ring along the line of action, once per revolution (m; mesh model ltca)" causality="parameter" variability="fixed" unit="m" min="0.0" start="0.0"/>
    <Float64 name="gear.gear2.runout.phase" valueReference="222" description="Phase of the runout of the second-stage gear at zero pinion angle (rad)" causality="parameter" variability="fixed" unit="rad" start="0.0"/>
    <Float64 name="gear.gear2.profileSlopeError" valueReference="223" description="Profile slope error of the second-stage gear over the active profile (m; positive = proud at the tip; mesh model ltca)" causality="parameter" variability="fixed" unit="m" start="0.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="107"/>
    <Output valueReference="108"/>
    <Output valueReference="109"/>
    <Output valueReference="110"/>
    <Output valueReference="111"/>
    <Output valueReference="112"/>
    <Output valueReference="113"/>
    <Output valueReference="114"/>
    <Output valueReference="115"/>
    <Output valueReference="116"/>
    <Output valueReference="117"/>
    <Output valueReference="118"/>
    <Output valueReference="119"/>
    <Output valueReference="120"/>
    <Output valueReference="121"/>
    <Output valueReference="122"/>
    <Output valueReference="123"/>
    <Output valueReference="124"/>
    <Output valueReference="125"/>
    <Output valueReference="126"/>
    <Output valueReference="127"/>
    <Output valueReference="128"/>
    <Output valueReference="129"/>
    <Output valueReference="130"/>
    <Output valueReference="131"/>
    <Output valueReference="132"/>
    <Output valueReference="133"/>
    <Output valueReference="134"/>
    <Output valueReference="135"/>
    <Output valueReference="136"/>
    <Output valueReference="137"/>
    <Output valueReference="138"/>
    <Output valueReference="139"/>
    <Output valueReference="140"/>
    <Output valueReference="141"/>
    <Output valueReference="142"/>
    <Output valueReference="143"/>
    <Output valueReference="144"/>
    <Output valueReference="145"/>
    <Output valueReference="146"/>
    <Output valueReference="147"/>
    <Output valueReference="148"/>
    <Output valueReference="149"/>
    <Output valueReference="150"/>
    <Output valueReference="151"/>
    <Output valueReference="152"/>
    <Output valueReference="153"/>
    <Output valueReference="154"/>
    <Output valueReference="155"/>
    <Output valueReference="156"/>
    <Output valueReference="157"/>
    <Output valueReference="158"/>
    <Output valueReference="159"/>
    <Output valueReference="160"/>
    <Output valueReference="161"/>
    <Output valueReference="162"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="127"/>
    <InitialUnknown valueReference="128"/>
    <InitialUnknown valueReference="129"/>
    <InitialUnknown valueReference="130"/>
    <InitialUnknown valueReference="131"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="137"/>
    <InitialUnknown valueReference="138"/>
    <InitialUnknown valueReference="139"/>
    <InitialUnknown valueReference="140"/>
    <InitialUnknown valueReference="141"/>
    <InitialUnknown valueReference="142"/>
    <InitialUnknown valueReference="143"/>
    <InitialUnknown valueReference="144"/>
    <InitialUnknown valueReference="145"/>
    <InitialUnknown valueReference="146"/>
    <InitialUnknown valueReference="147"/>
    <InitialUnknown valueReference="148"/>
    <InitialUnknown valueReference="149"/>
    <InitialUnknown valueReference="150"/>
    <InitialUnknown valueReference="151"/>
    <InitialUnknown valueReference="152"/>
    <InitialUnknown valueReference="153"/>
    <InitialUnknown valueReference="154"/>
    <InitialUnknown valueReference="155"/>
    <InitialUnknown valueReference="156"/>
    <InitialUnknown valueReference="157"/>
    <InitialUnknown valueReference="158"/>
    <InitialUnknown valueReference="159"/>
    <InitialUnknown valueReference="160"/>
    <InitialUnknown valueReference="161"/>
    <InitialUnknown valueReference="162"/>
  </ModelStructure>
</fmiModelDescription>
