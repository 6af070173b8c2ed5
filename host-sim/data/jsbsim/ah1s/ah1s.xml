<?xml version="1.0"?>
<!-- The AH-1S's mass and main-rotor installation as JSBSim 1.3 defines them (pip package
     jsbsim, aircraft/ah1s/ah1s.xml, by T. Kreitler): only the <mass_balance> and
     <propulsion> elements the monitor reads, with the file's values and units (tanks empty, as
     the model flies with electric engines). A fixture of the format for host-sim's tests;
     host-sim/data/SOURCES.md. -->
<fdm_config name="ah1s-jsbsim" release="ALPHA" version="2.0">
  <mass_balance>
    <emptywt unit="LBS"> 8500.0 </emptywt>
    <location name="CG" unit="IN">
      <x> 172.0 </x>
      <y> 0.0 </y>
      <z> 75.0 </z>
    </location>
  </mass_balance>
  <propulsion>
    <engine file="electric_1500hp">
      <thruster file="ah1s_rotor">
        <location unit="IN">
          <x> 176.0 </x>
          <y> 0.0 </y>
          <z> 153.0 </z>
        </location>
      </thruster>
    </engine>
    <tank number="0" type="FUEL">
      <contents unit="LBS"> 0.0 </contents>
    </tank>
    <tank number="1" type="FUEL">
      <contents unit="LBS"> 0.0 </contents>
    </tank>
  </propulsion>
</fdm_config>
