<?xml version="1.0"?>
<!-- The AH-1S main rotor's parameters as JSBSim 1.3 defines them (pip package jsbsim,
     aircraft/ah1s/Engines/ah1s_rotor.xml, by T. Kreitler): the FGRotor elements the monitor
     maps, with the file's values and units; JSBSim's own dynamics elements left out. A fixture
     of the format for host-sim's tests; host-sim/data/SOURCES.md. -->
<rotor name="ah1s_rotor">
  <diameter unit="FT"> 44.0 </diameter>
  <numblades> 2 </numblades>
  <gearratio> 20.37 </gearratio>
  <nominalrpm> 324.0 </nominalrpm>
  <chord unit="FT"> 2.25 </chord>
  <liftcurveslope> 6.0 </liftcurveslope>
  <twist> -0.175 </twist>
  <inflowlag> 0.09 </inflowlag>
</rotor>
