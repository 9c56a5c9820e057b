<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TwoStageGearbox" guid="{7b6eac45-80dc-de10-ccbd-dddcf3749fba}" description="System at the start values: speed drive with the input end held at the prescribed input.speed (an ideal speed source), output.loadTorque at the output, backlash tooth contact (stageN.mesh.contact), rectangular mesh stiffness in both stages, paper shaft element (95 DOF): the system of &apos;gearbox simulate&apos; (the paper&apos;s own, output end held, is &apos;gearbox simulate --paper&apos;). Finite-element dynamic model of the two-stage spur gear transmission of &apos;Finite Element Modeling of Two-Stage Spur Gear Transmission Systems&apos;: three shafts, four spur gears, two time-varying gear meshes with transmission error, six ball bearings with varying stiffness, Rayleigh damping, Newmark time integration. Speed drive: input.speed prescribed, drive.inputTorque the torque needed; torque drive: input.torque applied, shaft.input.speed integrated. output.loadTorque acts at the output in both. stageN.meshForceStepMax and stageN.meshForceStepMean are the maximum and time mean of each mesh force over the internal steps of every communication step; stageN.meshForce is its sample at the communication point, and a communication step that samples a mesh less than twice per mesh period is warned about once." version="0.1.0" license="MIT" generationTool="gearbox 0.1.0 (Rust, generated from src/fmu/table.rs)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TwoStageGearbox" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Category name="logCalls" description="Trace of FMI function calls and their arguments (status fmi2OK)"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (always reported)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (always reported)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.2" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="input.speed" valueReference="0" description="Input shaft speed: prescribed in speed drive, initial speed in torque drive" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="52.35987755982988"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="input.torque" valueReference="1" description="Input torque applied at the input end (torque drive only)" causality="input" variability="continuous">
      <Real unit="N.m" start="11.6"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="output.loadTorque" valueReference="2" description="Load torque at the output end (resisting the drive)" causality="input" variability="continuous">
      <Real unit="N.m" start="100.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="drive" valueReference="3" description="Drive mode: 1 = speed (input.speed prescribed, drive.inputTorque the needed torque), 2 = torque (input.torque applied, shaft.input.speed integrated)" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="boundary.torsion" valueReference="4" description="Torsional boundary: auto (speed drive: input_held, torque drive: inertias), free, input_held, output_held, both_held or inertias" causality="parameter" variability="fixed">
      <String start="auto"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="boundary.motorInertia" valueReference="5" description="Motor rotor inertia at the input end (boundary inertias)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" start="0.005"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="boundary.loadInertia" valueReference="6" description="Load inertia at the output end (boundary inertias)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="solver.timeStep" valueReference="7" description="Internal Newmark time step (each communication step is split into steps of this size, the last one shortened); 5e-6 s gives mesh force maxima converged to 1 % up to 2777 rpm (use 2.5e-6 s up to 5555 rpm)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="5e-6"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="solver.newmarkBeta" valueReference="8" description="Newmark beta (0 &lt; beta &lt;= 0.5)" causality="parameter" variability="fixed">
      <Real min="0.0" max="0.5" start="0.25"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="solver.newmarkGamma" valueReference="9" description="Newmark gamma (&gt;= 0.5)" causality="parameter" variability="fixed">
      <Real min="0.5" start="0.5"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="shaft.formulation" valueReference="10" description="Shaft element: paper (v, w, theta per node, shear and torsion) or timoshenko" causality="parameter" variability="fixed">
      <String start="paper"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="shaft.youngsModulus" valueReference="11" description="Young&apos;s modulus of the shafts (Timoshenko bending)" causality="parameter" variability="fixed">
      <Real unit="Pa" min="0.0" start="208000000000.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="shaft.shearModulus" valueReference="12" description="Shear modulus of the shafts" causality="parameter" variability="fixed">
      <Real unit="Pa" min="0.0" start="80000000000.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="shaft.density" valueReference="13" description="Density of the shafts" causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="0.0" start="7850.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="shaft.shearCoefficient" valueReference="14" description="Shear coefficient kappa of GA/(kappa l)" causality="parameter" variability="fixed">
      <Real min="0.0" start="1.1111111111111112"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="shaft.stiffnessFactor" valueReference="15" description="Shaft stiffness factor (1 = nominal)" causality="parameter" variability="fixed">
      <Real min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="shaft.rigid" valueReference="16" description="Rigid shafts: shaft stiffness times shaft.rigidFactor" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="shaft.rigidFactor" valueReference="17" description="Stiffness multiplier of the rigid-shaft model" causality="parameter" variability="fixed">
      <Real min="1.0" start="1000.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="shaft.input.length" valueReference="18" description="input shaft length" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.24"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="shaft.input.radius" valueReference="19" description="input shaft radius" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0125"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="shaft.input.elements" valueReference="20" description="Number of equal finite elements of the input shaft" causality="parameter" variability="fixed">
      <Integer min="1" max="200" start="12"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="shaft.input.bearingNode[1]" valueReference="21" description="Local 1-based node of the first bearing of the input shaft" causality="parameter" variability="fixed">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="shaft.input.bearingNode[2]" valueReference="22" description="Local 1-based node of the second bearing of the input shaft" causality="parameter" variability="fixed">
      <Integer min="1" start="13"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="shaft.intermediate.length" valueReference="23" description="intermediate shaft length" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.16"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="shaft.intermediate.radius" valueReference="24" description="intermediate shaft radius" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0125"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="shaft.intermediate.elements" valueReference="25" description="Number of equal finite elements of the intermediate shaft" causality="parameter" variability="fixed">
      <Integer min="1" max="200" start="8"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="shaft.intermediate.bearingNode[1]" valueReference="26" description="Local 1-based node of the first bearing of the intermediate shaft" causality="parameter" variability="fixed">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="shaft.intermediate.bearingNode[2]" valueReference="27" description="Local 1-based node of the second bearing of the intermediate shaft" causality="parameter" variability="fixed">
      <Integer min="1" start="9"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="shaft.output.length" valueReference="28" description="output shaft length" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.18"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="shaft.output.radius" valueReference="29" description="output shaft radius" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0125"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="shaft.output.elements" valueReference="30" description="Number of equal finite elements of the output shaft" causality="parameter" variability="fixed">
      <Integer min="1" max="200" start="9"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="shaft.output.bearingNode[1]" valueReference="31" description="Local 1-based node of the first bearing of the output shaft" causality="parameter" variability="fixed">
      <Integer min="1" start="1"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="shaft.output.bearingNode[2]" valueReference="32" description="Local 1-based node of the second bearing of the output shaft" causality="parameter" variability="fixed">
      <Integer min="1" start="10"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="gear.module" valueReference="33" description="Gear module" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0015"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="gear.pressureAngle" valueReference="34" description="Pressure angle" causality="parameter" variability="fixed">
      <Real unit="deg" min="0.0" max="45.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="gear.faceWidth" valueReference="35" description="Face width" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.012"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="gear.addendumCoefficient" valueReference="36" description="Addendum coefficient h_a*" causality="parameter" variability="fixed">
      <Real min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="gear.dedendumCoefficient" valueReference="37" description="Dedendum coefficient h_f*" causality="parameter" variability="fixed">
      <Real min="0.0" start="1.25"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="gear.rootFilletCoefficient" valueReference="38" description="Root fillet radius coefficient rho_f* of the basic rack" causality="parameter" variability="fixed">
      <Real min="0.0" start="0.38"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="gear.youngsModulus" valueReference="39" description="Young&apos;s modulus of the gears (potential-energy mesh stiffness)" causality="parameter" variability="fixed">
      <Real unit="Pa" min="0.0" start="210000000000.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="gear.poissonRatio" valueReference="40" description="Poisson&apos;s ratio of the gears (potential-energy mesh stiffness)" causality="parameter" variability="fixed">
      <Real min="0.0" max="0.5" start="0.3"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="gear.pinion1.teeth" valueReference="41" description="Number of teeth of the first-stage pinion (input shaft)" causality="parameter" variability="fixed">
      <Integer min="5" start="36"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="gear.pinion1.mass" valueReference="42" description="Mass of the first-stage pinion (input shaft)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0.0" start="0.16"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="gear.pinion1.polarInertia" valueReference="43" description="Polar moment of inertia of the first-stage pinion (input shaft)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" start="0.0002"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="gear.pinion1.diametralInertia" valueReference="44" description="Diametral moment of inertia of the first-stage pinion (input shaft) (Timoshenko shafts only)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="gear.pinion1.node" valueReference="45" description="Local 1-based node of the first-stage pinion (input shaft) on its shaft" causality="parameter" variability="fixed">
      <Integer min="1" start="7"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="gear.gear1.teeth" valueReference="46" description="Number of teeth of the first-stage gear (intermediate shaft)" causality="parameter" variability="fixed">
      <Integer min="5" start="90"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="gear.gear1.mass" valueReference="47" description="Mass of the first-stage gear (intermediate shaft)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0.0" start="1.3"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="gear.gear1.polarInertia" valueReference="48" description="Polar moment of inertia of the first-stage gear (intermediate shaft)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" start="0.00304"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="gear.gear1.diametralInertia" valueReference="49" description="Diametral moment of inertia of the first-stage gear (intermediate shaft) (Timoshenko shafts only)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" start="0.00152"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="gear.gear1.node" valueReference="50" description="Local 1-based node of the first-stage gear (intermediate shaft) on its shaft" causality="parameter" variability="fixed">
      <Integer min="1" start="3"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="gear.pinion2.teeth" valueReference="51" description="Number of teeth of the second-stage pinion (intermediate shaft)" causality="parameter" variability="fixed">
      <Integer min="5" start="29"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="gear.pinion2.mass" valueReference="52" description="Mass of the second-stage pinion (intermediate shaft)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0.0" start="0.09"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="gear.pinion2.polarInertia" valueReference="53" description="Polar moment of inertia of the second-stage pinion (intermediate shaft)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="gear.pinion2.diametralInertia" valueReference="54" description="Diametral moment of inertia of the second-stage pinion (intermediate shaft) (Timoshenko shafts only)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" start="5e-5"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="gear.pinion2.node" valueReference="55" description="Local 1-based node of the second-stage pinion (intermediate shaft) on its shaft" causality="parameter" variability="fixed">
      <Integer min="1" start="7"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="gear.gear2.teeth" valueReference="56" description="Number of teeth of the second-stage gear (output shaft)" causality="parameter" variability="fixed">
      <Integer min="5" start="100"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="gear.gear2.mass" valueReference="57" description="Mass of the second-stage gear (output shaft)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0.0" start="1.6"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="gear.gear2.polarInertia" valueReference="58" description="Polar moment of inertia of the second-stage gear (output shaft)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" start="0.00871"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="gear.gear2.diametralInertia" valueReference="59" description="Diametral moment of inertia of the second-stage gear (output shaft) (Timoshenko shafts only)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0.0" start="0.004355"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="gear.gear2.node" valueReference="60" description="Local 1-based node of the second-stage gear (output shaft) on its shaft" causality="parameter" variability="fixed">
      <Integer min="1" start="7"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="mesh.phaseAngle" valueReference="61" description="Two-stage phase angle beta between the stage centre lines" causality="parameter" variability="fixed">
      <Real unit="deg" min="54.0" max="306.0" start="180.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="stage1.mesh.model" valueReference="62" description="Mesh stiffness model of stage 1: constant, rectangular, iso6336, potential_energy, table or ltca (loaded tooth contact analysis with the relief and errors of the stage&apos;s gears)" causality="parameter" variability="fixed">
      <String start="rectangular"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="stage1.mesh.stiffness" valueReference="63" description="Mean mesh stiffness of stage 1 (constant and rectangular models)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="240000000.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="stage1.mesh.stiffnessRatio" valueReference="64" description="Double-contact / single-contact stiffness ratio of stage 1 (rectangular model)" causality="parameter" variability="fixed">
      <Real min="1.0" start="1.8"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="stage1.mesh.contactRatio" valueReference="65" description="Contact ratio of stage 1; 0 = from the gear geometry" causality="parameter" variability="fixed">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="stage1.mesh.tableFile" valueReference="66" description="CSV file of the table mesh stiffness model of stage 1 (relative paths: in the FMU&apos;s resources)" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="stage1.mesh.phase" valueReference="67" description="Mesh phase of stage 1: position in the mesh cycle at zero pinion angle (fraction of a cycle)" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="stage1.mesh.dampingRatio" valueReference="68" description="Mesh damping ratio of stage 1 (torsional mesh mode of the pair); 0 = none; tunable" causality="parameter" variability="tunable">
      <Real min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="stage1.te.amplitude[1]" valueReference="69" description="Transmission error amplitude of the first mesh harmonic, stage 1; tunable" causality="parameter" variability="tunable">
      <Real unit="m" min="0.0" start="2e-6"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="stage1.te.amplitude[2]" valueReference="70" description="Transmission error amplitude of the second mesh harmonic, stage 1; tunable" causality="parameter" variability="tunable">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="stage1.te.amplitude[3]" valueReference="71" description="Transmission error amplitude of the third mesh harmonic, stage 1; tunable" causality="parameter" variability="tunable">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="stage1.te.phase[1]" valueReference="72" description="Transmission error phase of the first mesh harmonic, stage 1; tunable" causality="parameter" variability="tunable">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="stage1.te.phase[2]" valueReference="73" description="Transmission error phase of the second mesh harmonic, stage 1; tunable" causality="parameter" variability="tunable">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="stage1.te.phase[3]" valueReference="74" description="Transmission error phase of the third mesh harmonic, stage 1; tunable" causality="parameter" variability="tunable">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="stage1.mesh.contact" valueReference="75" description="Tooth contact of stage 1: backlash (drive flank, free flight inside the backlash, back flank beyond it), single_flank (the teeth separate, no back flank) or linear (the linear spring that also pulls)" causality="parameter" variability="fixed">
      <String start="backlash"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="stage1.mesh.backlash" valueReference="76" description="Normal backlash of stage 1 along the line of action (default: the ISO/TR 10064-2 minimum for these gears; j_n = j_t cos(alpha) from a circumferential backlash j_t); tunable" causality="parameter" variability="tunable">
      <Real unit="m" min="0.0" start="0.0001015"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="stage1.mesh.backFlankStiffnessRatio" valueReference="77" description="Back-flank over drive-flank mesh stiffness of stage 1 (1 = symmetric teeth)" causality="parameter" variability="fixed">
      <Real min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="stage2.mesh.model" valueReference="78" description="Mesh stiffness model of stage 2: constant, rectangular, iso6336, potential_energy, table or ltca (loaded tooth contact analysis with the relief and errors of the stage&apos;s gears)" causality="parameter" variability="fixed">
      <String start="rectangular"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="stage2.mesh.stiffness" valueReference="79" description="Mean mesh stiffness of stage 2 (constant and rectangular models)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="240000000.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="stage2.mesh.stiffnessRatio" valueReference="80" description="Double-contact / single-contact stiffness ratio of stage 2 (rectangular model)" causality="parameter" variability="fixed">
      <Real min="1.0" start="1.8"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="stage2.mesh.contactRatio" valueReference="81" description="Contact ratio of stage 2; 0 = from the gear geometry" causality="parameter" variability="fixed">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="stage2.mesh.tableFile" valueReference="82" description="CSV file of the table mesh stiffness model of stage 2 (relative paths: in the FMU&apos;s resources)" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="stage2.mesh.phase" valueReference="83" description="Mesh phase of stage 2: position in the mesh cycle at zero pinion angle (fraction of a cycle)" causality="parameter" variability="fixed">
      <Real start="0.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="stage2.mesh.dampingRatio" valueReference="84" description="Mesh damping ratio of stage 2 (torsional mesh mode of the pair); 0 = none; tunable" causality="parameter" variability="tunable">
      <Real min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="stage2.te.amplitude[1]" valueReference="85" description="Transmission error amplitude of the first mesh harmonic, stage 2; tunable" causality="parameter" variability="tunable">
      <Real unit="m" min="0.0" start="2e-6"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="stage2.te.amplitude[2]" valueReference="86" description="Transmission error amplitude of the second mesh harmonic, stage 2; tunable" causality="parameter" variability="tunable">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="stage2.te.amplitude[3]" valueReference="87" description="Transmission error amplitude of the third mesh harmonic, stage 2; tunable" causality="parameter" variability="tunable">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="stage2.te.phase[1]" valueReference="88" description="Transmission error phase of the first mesh harmonic, stage 2; tunable" causality="parameter" variability="tunable">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="stage2.te.phase[2]" valueReference="89" description="Transmission error phase of the second mesh harmonic, stage 2; tunable" causality="parameter" variability="tunable">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="stage2.te.phase[3]" valueReference="90" description="Transmission error phase of the third mesh harmonic, stage 2; tunable" causality="parameter" variability="tunable">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="stage2.mesh.contact" valueReference="91" description="Tooth contact of stage 2: backlash (drive flank, free flight inside the backlash, back flank beyond it), single_flank (the teeth separate, no back flank) or linear (the linear spring that also pulls)" causality="parameter" variability="fixed">
      <String start="backlash"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="stage2.mesh.backlash" valueReference="92" description="Normal backlash of stage 2 along the line of action (default: the ISO/TR 10064-2 minimum for these gears; j_n = j_t cos(alpha) from a circumferential backlash j_t); tunable" causality="parameter" variability="tunable">
      <Real unit="m" min="0.0" start="0.00010224999999999998"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="stage2.mesh.backFlankStiffnessRatio" valueReference="93" description="Back-flank over drive-flank mesh stiffness of stage 2 (1 = symmetric teeth)" causality="parameter" variability="fixed">
      <Real min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="bearing.stiffness" valueReference="94" description="Static radial stiffness of each ball bearing" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="858000000.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="bearing.fluctuation" valueReference="95" description="Bearing stiffness fluctuation amplitude (ball passage), below bearing.stiffness; tunable" causality="parameter" variability="tunable">
      <Real unit="N/m" min="0.0" start="37000000.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="bearing.balls" valueReference="96" description="Number of balls per bearing" causality="parameter" variability="fixed">
      <Integer min="1" start="8"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="bearing.ballDiameter" valueReference="97" description="Ball diameter" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0087"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="bearing.pitchDiameter" valueReference="98" description="Pitch diameter" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.03765"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="bearing.phase" valueReference="99" description="Initial phase of the bearing stiffness fluctuation" causality="parameter" variability="fixed">
      <Real unit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="damping.mode" valueReference="100" description="Rayleigh damping given as coefficients (damping.alpha, damping.beta) or ratios (two frequency / ratio pairs)" causality="parameter" variability="fixed">
      <String start="ratios"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="damping.alpha" valueReference="101" description="Rayleigh alpha (mode coefficients); tunable (a change refactorises once)" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="damping.beta" valueReference="102" description="Rayleigh beta (mode coefficients); tunable (a change refactorises once)" causality="parameter" variability="tunable">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="damping.f1" valueReference="103" description="First frequency (mode ratios); tunable" causality="parameter" variability="tunable">
      <Real unit="Hz" min="0.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="damping.zeta1" valueReference="104" description="Damping ratio at damping.f1 (mode ratios); tunable" causality="parameter" variability="tunable">
      <Real min="0.0" max="1.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="damping.f2" valueReference="105" description="Second frequency (mode ratios); tunable" causality="parameter" variability="tunable">
      <Real unit="Hz" min="0.0" start="5000.0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="damping.zeta2" valueReference="106" description="Damping ratio at damping.f2 (mode ratios); tunable" causality="parameter" variability="tunable">
      <Real min="0.0" max="1.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="stage1.meshForce" valueReference="107" description="Dynamic mesh force of stage 1 along its line of action (positive = compressive)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="stage1.transmissionError" valueReference="108" description="Dynamic transmission error of stage 1 (mesh deflection along the line of action)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="stage1.meshStiffness" valueReference="109" description="Current mesh stiffness of stage 1" causality="output" variability="continuous">
      <Real unit="N/m" min="0.0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="stage2.meshForce" valueReference="110" description="Dynamic mesh force of stage 2 along its line of action (positive = compressive)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="stage2.transmissionError" valueReference="111" description="Dynamic transmission error of stage 2 (mesh deflection along the line of action)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="stage2.meshStiffness" valueReference="112" description="Current mesh stiffness of stage 2" causality="output" variability="continuous">
      <Real unit="N/m" min="0.0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="bearing[1].force.y" valueReference="113" description="Force of bearing 1 on its shaft, y (v) component" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="bearing[1].force.z" valueReference="114" description="Force of bearing 1 on its shaft, z (w) component" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="bearing[1].acceleration.y" valueReference="115" description="Acceleration of the shaft node at bearing 1, y (v) component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="bearing[1].acceleration.z" valueReference="116" description="Acceleration of the shaft node at bearing 1, z (w) component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="bearing[2].force.y" valueReference="117" description="Force of bearing 2 on its shaft, y (v) component" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="bearing[2].force.z" valueReference="118" description="Force of bearing 2 on its shaft, z (w) component" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="bearing[2].acceleration.y" valueReference="119" description="Acceleration of the shaft node at bearing 2, y (v) component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="bearing[2].acceleration.z" valueReference="120" description="Acceleration of the shaft node at bearing 2, z (w) component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="bearing[3].force.y" valueReference="121" description="Force of bearing 3 on its shaft, y (v) component" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="bearing[3].force.z" valueReference="122" description="Force of bearing 3 on its shaft, z (w) component" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="bearing[3].acceleration.y" valueReference="123" description="Acceleration of the shaft node at bearing 3, y (v) component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="bearing[3].acceleration.z" valueReference="124" description="Acceleration of the shaft node at bearing 3, z (w) component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="bearing[4].force.y" valueReference="125" description="Force of bearing 4 on its shaft, y (v) component" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="bearing[4].force.z" valueReference="126" description="Force of bearing 4 on its shaft, z (w) component" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="bearing[4].acceleration.y" valueReference="127" description="Acceleration of the shaft node at bearing 4, y (v) component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="bearing[4].acceleration.z" valueReference="128" description="Acceleration of the shaft node at bearing 4, z (w) component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="bearing[5].force.y" valueReference="129" description="Force of bearing 5 on its shaft, y (v) component" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="bearing[5].force.z" valueReference="130" description="Force of bearing 5 on its shaft, z (w) component" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="bearing[5].acceleration.y" valueReference="131" description="Acceleration of the shaft node at bearing 5, y (v) component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="bearing[5].acceleration.z" valueReference="132" description="Acceleration of the shaft node at bearing 5, z (w) component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="bearing[6].force.y" valueReference="133" description="Force of bearing 6 on its shaft, y (v) component" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="bearing[6].force.z" valueReference="134" description="Force of bearing 6 on its shaft, z (w) component" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="bearing[6].acceleration.y" valueReference="135" description="Acceleration of the shaft node at bearing 6, y (v) component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="bearing[6].acceleration.z" valueReference="136" description="Acceleration of the shaft node at bearing 6, z (w) component" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="shaft.input.speed" valueReference="137" description="Rotational speed of the input shaft (magnitude sense of the drive)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="shaft.input.angle" valueReference="138" description="Rotation angle of the input shaft since the start" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="shaft.intermediate.speed" valueReference="139" description="Rotational speed of the intermediate shaft (magnitude sense of the drive)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="shaft.intermediate.angle" valueReference="140" description="Rotation angle of the intermediate shaft since the start" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="shaft.output.speed" valueReference="141" description="Rotational speed of the output shaft (magnitude sense of the drive)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="shaft.output.angle" valueReference="142" description="Rotation angle of the output shaft since the start" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="drive.inputTorque" valueReference="143" description="Torque at the input end: in speed drive the torque needed to hold the prescribed speed, in torque drive the applied input torque" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="mesh.contactLoss" valueReference="144" description="True when the drive flanks of either stage are apart (free flight or back-flank contact) at the end of the last step, or the linear contact model&apos;s force is negative" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="energy.input" valueReference="145" description="Work of input.torque on the input end since the start (torque drive; 0 in speed drive)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="energy.output" valueReference="146" description="Work delivered against output.loadTorque at the output end since the start (torque drive)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="energy.damping" valueReference="147" description="Energy dissipated by Rayleigh and mesh damping since the start (torque drive)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="energy.excitation" valueReference="148" description="Work of the internal excitation (transmission-error forces, time-varying mesh and bearing stiffness) since the start (torque drive)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="energy.kinetic" valueReference="149" description="Kinetic energy now, rigid rotation and boundary inertias included (torque drive)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="energy.potential" valueReference="150" description="Strain energy of shafts, meshes and bearings now (torque drive); input - output - damping + excitation = change of kinetic + potential" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="power.input" valueReference="151" description="Input power: input.torque times the input-end speed (torque drive)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="power.output" valueReference="152" description="Output power: output.loadTorque times the output-end speed (torque drive)" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="stage1.meshForceStepMax" valueReference="153" description="Largest stage-1 mesh force over the internal steps of the last communication step" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="stage1.meshForceStepMean" valueReference="154" description="Time mean of the stage-1 mesh force over the last communication step (trapezoidal over the internal steps)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="stage2.meshForceStepMax" valueReference="155" description="Largest stage-2 mesh force over the internal steps of the last communication step" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="stage2.meshForceStepMean" valueReference="156" description="Time mean of the stage-2 mesh force over the last communication step (trapezoidal over the internal steps)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="stage1.contactState" valueReference="157" description="Contact state of stage 1 at the end of the last step: 1 drive flanks, 0 free flight inside the backlash, -1 back flanks" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="stage1.impacts" valueReference="158" description="Tooth impacts of stage 1 since the start (drive-flank contact made again after a separation, and back-flank hits)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="stage1.separationFraction" valueReference="159" description="Fraction of the last communication step that stage 1 spent without drive-flank contact" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="stage2.contactState" valueReference="160" description="Contact state of stage 2 at the end of the last step: 1 drive flanks, 0 free flight inside the backlash, -1 back flanks" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="stage2.impacts" valueReference="161" description="Tooth impacts of stage 2 since the start (drive-flank contact made again after a separation, and back-flank hits)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="stage2.separationFraction" valueReference="162" description="Fraction of the last communication step that stage 2 spent without drive-flank contact" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="energy.accounting" valueReference="163" description="Energy accounting of the torque drive (outputs energy.* and power.*; they stay 0 when false): about +34 % time per step" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="gear.pinion1.tipRelief.amount" valueReference="164" description="Tip relief of the first-stage pinion: material removed at the tip, normal to the profile (m; 0 = none; mesh model ltca)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="gear.pinion1.tipRelief.startRollAngle" valueReference="165" description="Tip relief of the first-stage pinion: roll angle where it starts (rad; 0 = not given; give at most one start, none = long relief to the point of single tooth contact)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="gear.pinion1.tipRelief.startDiameter" valueReference="166" description="Tip relief of the first-stage pinion: diameter where it starts (m; 0 = not given)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="gear.pinion1.tipRelief.startLength" valueReference="167" description="Tip relief of the first-stage pinion: its length along the path of contact (m; 0 = not given)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="gear.pinion1.tipRelief.shape" valueReference="168" description="Tip relief of the first-stage pinion: linear or parabolic" causality="parameter" variability="fixed">
      <String start="linear"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="gear.pinion1.rootRelief.amount" valueReference="169" description="Root relief of the first-stage pinion: material removed at the start of the active profile, normal to the profile (m; 0 = none; mesh model ltca)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="gear.pinion1.rootRelief.startRollAngle" valueReference="170" description="Root relief of the first-stage pinion: roll angle where it starts (rad; 0 = not given; give at most one start, none = long relief to the point of single tooth contact)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="gear.pinion1.rootRelief.startDiameter" valueReference="171" description="Root relief of the first-stage pinion: diameter where it starts (m; 0 = not given)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="gear.pinion1.rootRelief.startLength" valueReference="172" description="Root relief of the first-stage pinion: its length along the path of contact (m; 0 = not given)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="gear.pinion1.rootRelief.shape" valueReference="173" description="Root relief of the first-stage pinion: linear or parabolic" causality="parameter" variability="fixed">
      <String start="linear"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="gear.pinion1.pitchError.grade" valueReference="174" description="Random single pitch errors of the first-stage pinion within this ISO 1328-1 accuracy grade (1 to 12; 0 = none; mesh model ltca)" causality="parameter" variability="fixed">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="gear.pinion1.pitchError.seed" valueReference="175" description="Seed of the random pitch errors of the first-stage pinion" causality="parameter" variability="fixed">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="gear.pinion1.runout.amount" valueReference="176" description="Runout of the first-stage pinion: eccentricity of its tooth ring along the line of action, once per revolution (m; mesh model ltca)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="gear.pinion1.runout.phase" valueReference="177" description="Phase of the runout of the first-stage pinion at zero pinion angle (rad)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="gear.pinion1.profileSlopeError" valueReference="178" description="Profile slope error of the first-stage pinion over the active profile (m; positive = proud at the tip; mesh model ltca)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="gear.gear1.tipRelief.amount" valueReference="179" description="Tip relief of the first-stage gear: material removed at the tip, normal to the profile (m; 0 = none; mesh model ltca)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="gear.gear1.tipRelief.startRollAngle" valueReference="180" description="Tip relief of the first-stage gear: roll angle where it starts (rad; 0 = not given; give at most one start, none = long relief to the point of single tooth contact)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="gear.gear1.tipRelief.startDiameter" valueReference="181" description="Tip relief of the first-stage gear: diameter where it starts (m; 0 = not given)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="gear.gear1.tipRelief.startLength" valueReference="182" description="Tip relief of the first-stage gear: its length along the path of contact (m; 0 = not given)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="gear.gear1.tipRelief.shape" valueReference="183" description="Tip relief of the first-stage gear: linear or parabolic" causality="parameter" variability="fixed">
      <String start="linear"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="gear.gear1.rootRelief.amount" valueReference="184" description="Root relief of the first-stage gear: material removed at the start of the active profile, normal to the profile (m; 0 = none; mesh model ltca)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="gear.gear1.rootRelief.startRollAngle" valueReference="185" description="Root relief of the first-stage gear: roll angle where it starts (rad; 0 = not given; give at most one start, none = long relief to the point of single tooth contact)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="gear.gear1.rootRelief.startDiameter" valueReference="186" description="Root relief of the first-stage gear: diameter where it starts (m; 0 = not given)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="gear.gear1.rootRelief.startLength" valueReference="187" description="Root relief of the first-stage gear: its length along the path of contact (m; 0 = not given)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="gear.gear1.rootRelief.shape" valueReference="188" description="Root relief of the first-stage gear: linear or parabolic" causality="parameter" variability="fixed">
      <String start="linear"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="gear.gear1.pitchError.grade" valueReference="189" description="Random single pitch errors of the first-stage gear within this ISO 1328-1 accuracy grade (1 to 12; 0 = none; mesh model ltca)" causality="parameter" variability="fixed">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="gear.gear1.pitchError.seed" valueReference="190" description="Seed of the random pitch errors of the first-stage gear" causality="parameter" variability="fixed">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="gear.gear1.runout.amount" valueReference="191" description="Runout of the first-stage gear: eccentricity of its tooth ring along the line of action, once per revolution (m; mesh model ltca)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="gear.gear1.runout.phase" valueReference="192" description="Phase of the runout of the first-stage gear at zero pinion angle (rad)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="gear.gear1.profileSlopeError" valueReference="193" description="Profile slope error of the first-stage gear over the active profile (m; positive = proud at the tip; mesh model ltca)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="gear.pinion2.tipRelief.amount" valueReference="194" description="Tip relief of the second-stage pinion: material removed at the tip, normal to the profile (m; 0 = none; mesh model ltca)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="gear.pinion2.tipRelief.startRollAngle" valueReference="195" description="Tip relief of the second-stage pinion: roll angle where it starts (rad; 0 = not given; give at most one start, none = long relief to the point of single tooth contact)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="gear.pinion2.tipRelief.startDiameter" valueReference="196" description="Tip relief of the second-stage pinion: diameter where it starts (m; 0 = not given)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="gear.pinion2.tipRelief.startLength" valueReference="197" description="Tip relief of the second-stage pinion: its length along the path of contact (m; 0 = not given)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="gear.pinion2.tipRelief.shape" valueReference="198" description="Tip relief of the second-stage pinion: linear or parabolic" causality="parameter" variability="fixed">
      <String start="linear"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="gear.pinion2.rootRelief.amount" valueReference="199" description="Root relief of the second-stage pinion: material removed at the start of the active profile, normal to the profile (m; 0 = none; mesh model ltca)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="gear.pinion2.rootRelief.startRollAngle" valueReference="200" description="Root relief of the second-stage pinion: roll angle where it starts (rad; 0 = not given; give at most one start, none = long relief to the point of single tooth contact)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="gear.pinion2.rootRelief.startDiameter" valueReference="201" description="Root relief of the second-stage pinion: diameter where it starts (m; 0 = not given)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="gear.pinion2.rootRelief.startLength" valueReference="202" description="Root relief of the second-stage pinion: its length along the path of contact (m; 0 = not given)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="gear.pinion2.rootRelief.shape" valueReference="203" description="Root relief of the second-stage pinion: linear or parabolic" causality="parameter" variability="fixed">
      <String start="linear"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="gear.pinion2.pitchError.grade" valueReference="204" description="Random single pitch errors of the second-stage pinion within this ISO 1328-1 accuracy grade (1 to 12; 0 = none; mesh model ltca)" causality="parameter" variability="fixed">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="gear.pinion2.pitchError.seed" valueReference="205" description="Seed of the random pitch errors of the second-stage pinion" causality="parameter" variability="fixed">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="gear.pinion2.runout.amount" valueReference="206" description="Runout of the second-stage pinion: eccentricity of its tooth ring along the line of action, once per revolution (m; mesh model ltca)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="gear.pinion2.runout.phase" valueReference="207" description="Phase of the runout of the second-stage pinion at zero pinion angle (rad)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="gear.pinion2.profileSlopeError" valueReference="208" description="Profile slope error of the second-stage pinion over the active profile (m; positive = proud at the tip; mesh model ltca)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="gear.gear2.tipRelief.amount" valueReference="209" description="Tip relief of the second-stage gear: material removed at the tip, normal to the profile (m; 0 = none; mesh model ltca)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="gear.gear2.tipRelief.startRollAngle" valueReference="210" description="Tip relief of the second-stage gear: roll angle where it starts (rad; 0 = not given; give at most one start, none = long relief to the point of single tooth contact)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="gear.gear2.tipRelief.startDiameter" valueReference="211" description="Tip relief of the second-stage gear: diameter where it starts (m; 0 = not given)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="gear.gear2.tipRelief.startLength" valueReference="212" description="Tip relief of the second-stage gear: its length along the path of contact (m; 0 = not given)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="gear.gear2.tipRelief.shape" valueReference="213" description="Tip relief of the second-stage gear: linear or parabolic" causality="parameter" variability="fixed">
      <String start="linear"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="gear.gear2.rootRelief.amount" valueReference="214" description="Root relief of the second-stage gear: material removed at the start of the active profile, normal to the profile (m; 0 = none; mesh model ltca)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="gear.gear2.rootRelief.startRollAngle" valueReference="215" description="Root relief of the second-stage gear: roll angle where it starts (rad; 0 = not given; give at most one start, none = long relief to the point of single tooth contact)" causality="parameter" variability="fixed">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="gear.gear2.rootRelief.startDiameter" valueReference="216" description="Root relief of the second-stage gear: diameter where it starts (m; 0 = not given)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="gear.gear2.rootRelief.startLength" valueReference="217" description="Root relief of the second-stage gear: its length along the path of contact (m; 0 = not given)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="gear.gear2.rootRelief.shape" valueReference="218" description="Root relief of the second-stage gear: linear or parabolic" causality="parameter" variability="fixed">
      <String start="linear"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="gear.gear2.pitchError.grade" valueReference="219" description="Random single pitch errors of the second-stage gear within this ISO 1328-1 accuracy grade (1 to 12; 0 = none; mesh model ltca)" causality="parameter" variability="fixed">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="gear.gear2.pitchError.seed" valueReference="220" description="Seed of the random pitch errors of the second-stage gear" causality="parameter" variability="fixed">
      <Integer min="0" start="0"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="gear.gear2.runout.amount" valueReference="221" description="Runout of the second-stage gear: eccentricity of its tooth ring along the line of action, once per revolution (m; mesh model ltca)" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="gear.gear2.runout.phase" valueReference="222" description="Phase of the runout of the second-stage gear at zero pinion angle (rad)" causality="parameter" variability="fixed">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="gear.gear2.profileSlopeError" valueReference="223" description="Profile slope error of the second-stage gear over the active profile (m; positive = proud at the tip; mesh model ltca)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
