<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_street_06, osm/parma.osm cropped to bbox 10.3207340,44.8106500,10.3245390,44.8133500, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604443.96,-4962914.89" convBoundary="0.00,0.00,280.83,4.57" origBoundary="10.320860,44.812000,10.324412,44.812000" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1050000_0" function="internal">
        <lane id=":1050000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="142.33,7.11 138.33,7.05"/>
        <lane id=":1050000_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="142.38,3.91 138.38,3.85"/>
    </edge>
    <edge id=":1050000_2" function="internal">
        <lane id=":1050000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="138.49,-2.55 142.49,-2.49"/>
        <lane id=":1050000_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="138.44,0.65 142.44,0.71"/>
    </edge>
    <edge id=":1050000_c0" function="crossing" crossingEdges="1050000#1 -1050000#1">
        <lane id=":1050000_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="140.51,-4.12 140.31,8.68" outlineShape="142.52,-4.19 142.30,8.71 138.31,8.65 142.31,8.71 138.31,8.65 138.52,-4.15"/>
    </edge>
    <edge id=":1050000_c1" function="crossing" crossingEdges="-1050000#0 1050000#0">
        <lane id=":1050000_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="140.31,8.68 140.51,-4.12" outlineShape="138.31,8.65 138.51,-4.15 142.51,-4.09 142.56,-7.09 138.56,-7.15 138.52,-4.25 142.51,-4.09 142.31,8.71 138.31,8.65 138.26,11.65 142.26,11.71 142.30,8.71"/>
    </edge>
    <edge id=":1050000_w0" function="walkingarea">
        <lane id=":1050000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="142.31,8.71 138.31,8.65 138.26,11.65 142.26,11.71 142.30,8.71 138.31,8.65"/>
    </edge>
    <edge id=":1050000_w1" function="walkingarea">
        <lane id=":1050000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="138.52,-4.15 142.51,-4.09 142.56,-7.09 138.56,-7.15 138.51,-4.15 142.51,-4.09"/>
    </edge>
    <edge id=":1050001_0" function="internal">
        <lane id=":1050001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="199.07,8.04 195.07,7.98"/>
        <lane id=":1050001_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="199.12,4.84 195.12,4.78"/>
    </edge>
    <edge id=":1050001_2" function="internal">
        <lane id=":1050001_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="195.23,-1.62 199.23,-1.56"/>
        <lane id=":1050001_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="195.18,1.58 199.18,1.64"/>
    </edge>
    <edge id=":1050001_c0" function="crossing" crossingEdges="1050000#2 -1050000#2">
        <lane id=":1050001_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="197.25,-3.19 197.05,9.61" outlineShape="199.25,-3.16 199.05,9.64 195.05,9.58 195.00,12.58 199.00,12.64 199.04,9.74 195.05,9.58 195.25,-3.22 195.29,-5.22 195.26,-3.22"/>
    </edge>
    <edge id=":1050001_c1" function="crossing" crossingEdges="-1050000#1 1050000#1">
        <lane id=":1050001_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="197.05,9.61 197.25,-3.19" outlineShape="195.05,9.58 195.26,-3.22 199.25,-3.16 195.25,-3.22 199.25,-3.16 199.04,9.64"/>
    </edge>
    <edge id=":1050001_w0" function="walkingarea">
        <lane id=":1050001_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="199.04,9.64 195.05,9.58 195.00,12.58 199.00,12.64 199.05,9.64 195.05,9.58"/>
    </edge>
    <edge id=":1050001_w1" function="walkingarea">
        <lane id=":1050001_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="195.25,-3.22 199.25,-3.16 199.30,-6.16 195.30,-6.22 195.26,-3.22 199.25,-3.16"/>
    </edge>
    <edge id=":1050002_w0" function="walkingarea">
        <lane id=":1050002_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="0.10,-6.40 0.15,-9.40 -0.15,9.40 -0.10,6.40"/>
    </edge>
    <edge id=":1050003_w0" function="walkingarea">
        <lane id=":1050003_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="280.73,10.97 280.68,13.97 280.98,-4.83 280.93,-1.83"/>
    </edge>

    <edge id="-1050000#0" from="1050000" to="1050002" name="Via street 06 1" priority="11" type="highway.secondary">
        <lane id="-1050000#0_0" index="0" allow="pedestrian" speed="13.89" length="138.43" width="3.00" shape="138.28,10.15 -0.13,7.90"/>
        <lane id="-1050000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="138.43" shape="138.33,7.05 -0.08,4.80"/>
        <lane id="-1050000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="138.43" shape="138.38,3.85 -0.03,1.60"/>
    </edge>
    <edge id="-1050000#1" from="1050001" to="1050000" name="Via street 06 1" priority="11" type="highway.secondary">
        <lane id="-1050000#1_0" index="0" allow="pedestrian" speed="13.89" length="52.75" width="3.00" shape="195.02,11.08 142.28,10.21"/>
        <lane id="-1050000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="52.75" shape="195.07,7.98 142.33,7.11"/>
        <lane id="-1050000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="52.75" shape="195.12,4.78 142.38,3.91"/>
    </edge>
    <edge id="-1050000#2" from="1050003" to="1050001" name="Via street 06 1" priority="11" type="highway.secondary">
        <lane id="-1050000#2_0" index="0" allow="pedestrian" speed="13.89" length="81.69" width="3.00" shape="280.70,12.47 199.02,11.14"/>
        <lane id="-1050000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="81.69" shape="280.75,9.37 199.07,8.04"/>
        <lane id="-1050000#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="81.69" shape="280.80,6.17 199.12,4.84"/>
    </edge>
    <edge id="1050000#0" from="1050002" to="1050000" name="Via street 06 1" priority="11" type="highway.secondary">
        <lane id="1050000#0_0" index="0" allow="pedestrian" speed="13.89" length="138.43" width="3.00" shape="0.13,-7.90 138.54,-5.65"/>
        <lane id="1050000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="138.43" shape="0.08,-4.80 138.49,-2.55"/>
        <lane id="1050000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="138.43" shape="0.03,-1.60 138.44,0.65"/>
    </edge>
    <edge id="1050000#1" from="1050000" to="1050001" name="Via street 06 1" priority="11" type="highway.secondary">
        <lane id="1050000#1_0" index="0" allow="pedestrian" speed="13.89" length="52.75" width="3.00" shape="142.54,-5.59 195.28,-4.72"/>
        <lane id="1050000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="52.75" shape="142.49,-2.49 195.23,-1.62"/>
        <lane id="1050000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="52.75" shape="142.44,0.71 195.18,1.58"/>
    </edge>
    <edge id="1050000#2" from="1050001" to="1050003" name="Via street 06 1" priority="11" type="highway.secondary">
        <lane id="1050000#2_0" index="0" allow="pedestrian" speed="13.89" length="81.69" width="3.00" shape="199.28,-4.66 280.96,-3.33"/>
        <lane id="1050000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="81.69" shape="199.23,-1.56 280.91,-0.23"/>
        <lane id="1050000#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="81.69" shape="199.18,1.64 280.86,2.97"/>
    </edge>

    <tlLogic id="1050000" type="static" programID="0" offset="0">
        <phase duration="77" state="GGGGrr"/>
        <phase duration="3"  state="yyyyrr"/>
        <phase duration="5"  state="rrrrGG"/>
        <phase duration="5"  state="rrrrrr"/>
    </tlLogic>

    <junction id="1050000" type="traffic_light" x="140.41" y="2.28" incLanes="-1050000#1_0 -1050000#1_1 -1050000#1_2 1050000#0_0 1050000#0_1 1050000#0_2 :1050000_w1_0 :1050000_w0_0" intLanes=":1050000_0_0 :1050000_0_1 :1050000_2_0 :1050000_2_1 :1050000_c0_0 :1050000_c1_0" shape="142.26,11.71 142.56,-7.09 138.56,-7.15 138.26,11.65">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1050001" type="priority" x="197.15" y="3.21" incLanes="-1050000#2_0 -1050000#2_1 -1050000#2_2 1050000#1_0 1050000#1_1 1050000#1_2 :1050001_w1_0 :1050001_w0_0" intLanes=":1050001_0_0 :1050001_0_1 :1050001_2_0 :1050001_2_1 :1050001_c0_0 :1050001_c1_0" shape="199.00,12.64 199.30,-6.16 195.30,-6.22 195.00,12.58">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1050002" type="dead_end" x="0.00" y="0.00" incLanes="-1050000#0_0 -1050000#0_1 -1050000#0_2" intLanes="" shape="0.00,0.00 -0.15,9.40 0.00,0.00"/>
    <junction id="1050003" type="dead_end" x="280.83" y="4.57" incLanes="1050000#2_0 1050000#2_1 1050000#2_2" intLanes="" shape="280.83,4.57 280.98,-4.83 280.83,4.57"/>

    <connection from="-1050000#1" to="-1050000#0" fromLane="1" toLane="1" via=":1050000_0_0" tl="1050000" linkIndex="0" dir="s" state="O"/>
    <connection from="-1050000#1" to="-1050000#0" fromLane="2" toLane="2" via=":1050000_0_1" tl="1050000" linkIndex="1" dir="s" state="O"/>
    <connection from="-1050000#2" to="-1050000#1" fromLane="1" toLane="1" via=":1050001_0_0" dir="s" state="M"/>
    <connection from="-1050000#2" to="-1050000#1" fromLane="2" toLane="2" via=":1050001_0_1" dir="s" state="M"/>
    <connection from="1050000#0" to="1050000#1" fromLane="1" toLane="1" via=":1050000_2_0" tl="1050000" linkIndex="2" dir="s" state="O"/>
    <connection from="1050000#0" to="1050000#1" fromLane="2" toLane="2" via=":1050000_2_1" tl="1050000" linkIndex="3" dir="s" state="O"/>
    <connection from="1050000#1" to="1050000#2" fromLane="1" toLane="1" via=":1050001_2_0" dir="s" state="M"/>
    <connection from="1050000#1" to="1050000#2" fromLane="2" toLane="2" via=":1050001_2_1" dir="s" state="M"/>

    <connection from=":1050000_0" to="-1050000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1050000_0" to="-1050000#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1050000_2" to="1050000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1050000_2" to="1050000#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1050001_0" to="-1050000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1050001_0" to="-1050000#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1050001_2" to="1050000#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1050001_2" to="1050000#2" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":1050000_c0" to=":1050000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1050000_c1" to=":1050000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1050000_w0" to=":1050000_c1" fromLane="0" toLane="0" tl="1050000" linkIndex="5" dir="s" state="m"/>
    <connection from=":1050000_w0" to="-1050000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1050000#1" to=":1050000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1050000_w1" to=":1050000_c0" fromLane="0" toLane="0" tl="1050000" linkIndex="4" dir="s" state="m"/>
    <connection from=":1050000_w1" to="1050000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1050000#0" to=":1050000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1050001_c0" to=":1050001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1050001_c1" to=":1050001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1050001_w0" to=":1050001_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1050001_w0" to="-1050000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1050000#2" to=":1050001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1050001_w1" to=":1050001_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1050001_w1" to="1050000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1050000#1" to=":1050001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1050002_w0" to="1050000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1050000#0" to=":1050002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1050003_w0" to="-1050000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1050000#2" to=":1050003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
