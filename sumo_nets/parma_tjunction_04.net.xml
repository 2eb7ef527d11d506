<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_tjunction_04, osm/parma.osm cropped to bbox 10.3100790,44.8068710,10.3138840,44.8095700, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-603608.26,-4962344.82" convBoundary="0.00,0.00,280.82,141.14" origBoundary="10.310206,44.806961,10.313757,44.808221" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="2.00"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1110000_0" function="internal">
        <lane id=":1110000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.48" shape="150.52,140.64 136.04,140.41"/>
    </edge>
    <edge id=":1110000_1" function="internal">
        <lane id=":1110000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.87" length="4.94" shape="150.52,140.64 145.64,139.85"/>
    </edge>
    <edge id=":1110000_6" function="internal">
        <lane id=":1110000_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.87" length="13.31" shape="145.64,139.85 145.35,139.81 142.49,137.50 141.93,133.73 143.69,128.49"/>
    </edge>
    <edge id=":1110000_2" function="internal">
        <lane id=":1110000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.29" length="11.18" shape="146.57,129.89 145.46,133.15 145.76,135.49 147.46,136.92 150.57,137.44"/>
    </edge>
    <edge id=":1110000_3" function="internal">
        <lane id=":1110000_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.13" length="15.55" shape="146.57,129.89 143.97,134.53 141.35,137.82 138.71,139.78 136.04,140.41"/>
    </edge>
    <edge id=":1110000_4" function="internal">
        <lane id=":1110000_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.94" length="7.97" shape="136.09,137.21 137.81,136.69 139.65,135.06 141.61,132.33 141.78,132.01"/>
    </edge>
    <edge id=":1110000_5" function="internal">
        <lane id=":1110000_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.48" shape="136.09,137.21 150.57,137.44"/>
    </edge>
    <edge id=":1110000_7" function="internal">
        <lane id=":1110000_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.94" length="4.00" shape="141.78,132.01 143.69,128.49"/>
    </edge>
    <edge id=":1110000_c0" function="crossing" crossingEdges="1110000#1 -1110000#1">
        <lane id=":1110000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="148.60,135.81 148.50,142.21" outlineShape="150.60,135.84 150.50,142.24 150.50,142.34 150.50,142.24 146.50,142.18 146.60,135.78 147.21,133.65 147.40,134.49 148.04,135.22 149.11,135.67"/>
    </edge>
    <edge id=":1110000_c1" function="crossing" crossingEdges="1110001#0 -1110001#0">
        <lane id=":1110000_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="141.38,129.59 147.13,132.39" outlineShape="142.25,127.79 148.01,130.60 147.38,132.18 147.18,133.47 147.40,134.49 147.79,134.94 140.36,131.32 141.02,130.19"/>
    </edge>
    <edge id=":1110000_c2" function="crossing" crossingEdges="-1110000#0 1110000#0">
        <lane id=":1110000_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="138.02,142.04 138.12,135.64" outlineShape="136.02,142.01 136.12,135.61 136.12,135.51 136.93,135.40 137.82,134.76 138.80,133.67 139.25,133.04 140.12,135.67 140.02,142.07"/>
    </edge>
    <edge id=":1110000_w0" function="walkingarea">
        <lane id=":1110000_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.19" width="4.00" shape="140.02,142.07 136.02,142.01 135.97,145.01 150.45,145.24 150.50,142.24 146.50,142.18"/>
    </edge>
    <edge id=":1110000_w1" function="walkingarea">
        <lane id=":1110000_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="150.60,135.84 150.65,132.84 149.81,131.47 148.01,130.59 147.38,132.18 147.18,133.47 147.40,134.49 148.04,135.22 149.11,135.67"/>
    </edge>
    <edge id=":1110000_w2" function="walkingarea">
        <lane id=":1110000_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.99" width="4.00" shape="142.25,127.79 140.46,126.92 136.17,132.61 136.12,135.61 136.93,135.40 137.82,134.76 138.80,133.67 139.87,132.15 141.02,130.19"/>
    </edge>
    <edge id=":1110001_0" function="internal">
        <lane id=":1110001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="186.90,141.22 182.90,141.16"/>
    </edge>
    <edge id=":1110001_1" function="internal">
        <lane id=":1110001_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="182.96,137.96 186.96,138.02"/>
    </edge>
    <edge id=":1110001_c0" function="crossing" crossingEdges="1110000#2 -1110000#2">
        <lane id=":1110001_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="184.98,136.39 184.88,142.79" outlineShape="186.98,136.42 186.88,142.82 182.88,142.86 182.83,145.76 186.83,145.82 186.88,142.82 182.88,142.76 186.88,142.82 182.88,142.76 182.98,136.36"/>
    </edge>
    <edge id=":1110001_c1" function="crossing" crossingEdges="-1110000#1 1110000#1">
        <lane id=":1110001_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="184.88,142.79 184.98,136.39" outlineShape="182.88,142.76 182.98,136.36 186.98,136.42 187.03,133.42 183.03,133.36 182.98,136.26 186.98,136.42 186.88,142.82 186.85,144.82 186.88,142.82"/>
    </edge>
    <edge id=":1110001_w0" function="walkingarea">
        <lane id=":1110001_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="186.88,142.82 182.88,142.76 182.83,145.76 186.83,145.82 186.88,142.82 182.88,142.76"/>
    </edge>
    <edge id=":1110001_w1" function="walkingarea">
        <lane id=":1110001_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="182.98,136.36 186.98,136.42 187.03,133.42 183.03,133.36 182.98,136.36 186.98,136.42"/>
    </edge>
    <edge id=":1110002_w0" function="walkingarea">
        <lane id=":1110002_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="0.05,133.41 0.10,130.41 -0.10,142.81 -0.05,139.81"/>
    </edge>
    <edge id=":1110003_w0" function="walkingarea">
        <lane id=":1110003_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="280.77,144.34 280.72,147.34 280.92,134.94 280.87,137.94"/>
    </edge>
    <edge id=":1110005_0" function="internal">
        <lane id=":1110005_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="192.91,34.87 191.16,38.47"/>
    </edge>
    <edge id=":1110005_1" function="internal">
        <lane id=":1110005_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="188.29,37.07 190.04,33.47"/>
    </edge>
    <edge id=":1110005_c0" function="crossing" crossingEdges="1110001#1 -1110001#1">
        <lane id=":1110005_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="187.72,34.57 193.48,37.37" outlineShape="188.60,32.77 194.35,35.58 192.69,39.21 194.40,40.05 196.15,36.45 194.35,35.58 192.60,39.17 194.35,35.58 192.60,39.17 186.85,36.36"/>
    </edge>
    <edge id=":1110005_c1" function="crossing" crossingEdges="-1110001#0 1110001#0">
        <lane id=":1110005_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="193.48,37.37 187.72,34.57" outlineShape="192.60,39.17 186.85,36.36 188.60,32.77 186.80,31.89 185.05,35.49 186.76,36.32 188.60,32.77 194.35,35.58 192.60,39.17 194.40,40.05 196.15,36.45 194.35,35.58"/>
    </edge>
    <edge id=":1110005_w0" function="walkingarea">
        <lane id=":1110005_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="194.35,35.58 192.60,39.17 194.40,40.05 196.15,36.45 194.35,35.58 192.60,39.17"/>
    </edge>
    <edge id=":1110005_w1" function="walkingarea">
        <lane id=":1110005_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="186.85,36.36 188.60,32.77 186.80,31.89 185.05,35.49 186.85,36.36 188.60,32.77"/>
    </edge>
    <edge id=":1110006_w0" function="walkingarea">
        <lane id=":1110006_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="211.03,1.40 212.82,2.28 203.48,-2.28 205.27,-1.40"/>
    </edge>

    <edge id="-1110000#0" from="1110000" to="1110002" name="Via tjunction 04 1" priority="10" type="highway.tertiary">
        <lane id="-1110000#0_0" index="0" allow="pedestrian" speed="13.89" length="136.09" width="3.00" shape="135.99,143.51 -0.08,141.31"/>
        <lane id="-1110000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="136.09" shape="136.04,140.41 -0.03,138.21"/>
    </edge>
    <edge id="-1110000#1" from="1110001" to="1110000" name="Via tjunction 04 1" priority="10" type="highway.tertiary">
        <lane id="-1110000#1_0" index="0" allow="pedestrian" speed="13.89" length="32.39" width="3.00" shape="182.86,144.26 150.47,143.74"/>
        <lane id="-1110000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.39" shape="182.90,141.16 150.52,140.64"/>
    </edge>
    <edge id="-1110000#2" from="1110003" to="1110001" name="Via tjunction 04 1" priority="10" type="highway.tertiary">
        <lane id="-1110000#2_0" index="0" allow="pedestrian" speed="13.89" length="93.90" width="3.00" shape="280.74,145.84 186.85,144.32"/>
        <lane id="-1110000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="93.90" shape="280.79,142.74 186.90,141.22"/>
    </edge>
    <edge id="-1110001#0" from="1110005" to="1110000" name="Via tjunction 04 2" priority="3" type="highway.residential" shape="190.60,35.97 143.04,133.48 140.41,138.88">
        <lane id="-1110001#0_0" index="0" allow="pedestrian" speed="8.33" length="101.72" width="2.00" shape="193.50,39.61 148.91,131.03"/>
        <lane id="-1110001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="101.72" shape="191.16,38.47 146.57,129.89"/>
    </edge>
    <edge id="-1110001#1" from="1110006" to="1110005" name="Via tjunction 04 2" priority="3" type="highway.residential">
        <lane id="-1110001#1_0" index="0" allow="pedestrian" speed="8.33" length="38.02" width="2.00" shape="211.92,1.84 195.25,36.01"/>
        <lane id="-1110001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="38.02" shape="209.59,0.70 192.91,34.87"/>
    </edge>
    <edge id="1110000#0" from="1110002" to="1110000" name="Via tjunction 04 1" priority="10" type="highway.tertiary">
        <lane id="1110000#0_0" index="0" allow="pedestrian" speed="13.89" length="136.09" width="3.00" shape="0.08,131.91 136.14,134.11"/>
        <lane id="1110000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="136.09" shape="0.03,135.01 136.09,137.21"/>
    </edge>
    <edge id="1110000#1" from="1110000" to="1110001" name="Via tjunction 04 1" priority="10" type="highway.tertiary">
        <lane id="1110000#1_0" index="0" allow="pedestrian" speed="13.89" length="32.39" width="3.00" shape="150.62,134.34 183.01,134.86"/>
        <lane id="1110000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.39" shape="150.57,137.44 182.96,137.96"/>
    </edge>
    <edge id="1110000#2" from="1110001" to="1110003" name="Via tjunction 04 1" priority="10" type="highway.tertiary">
        <lane id="1110000#2_0" index="0" allow="pedestrian" speed="13.89" length="93.90" width="3.00" shape="187.01,134.92 280.90,136.44"/>
        <lane id="1110000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="93.90" shape="186.96,138.02 280.85,139.54"/>
    </edge>
    <edge id="1110001#0" from="1110000" to="1110005" name="Via tjunction 04 2" priority="3" type="highway.residential" shape="140.41,138.88 143.04,133.48 190.60,35.97">
        <lane id="1110001#0_0" index="0" allow="pedestrian" speed="8.33" length="101.72" width="2.00" shape="141.35,127.35 185.95,35.93"/>
        <lane id="1110001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="101.72" shape="143.69,128.49 188.29,37.07"/>
    </edge>
    <edge id="1110001#1" from="1110005" to="1110006" name="Via tjunction 04 2" priority="3" type="highway.residential">
        <lane id="1110001#1_0" index="0" allow="pedestrian" speed="8.33" length="38.02" width="2.00" shape="187.70,32.33 204.38,-1.84"/>
        <lane id="1110001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="38.02" shape="190.04,33.47 206.71,-0.70"/>
    </edge>

    <junction id="1110000" type="priority" x="140.41" y="138.88" incLanes="-1110000#1_0 -1110000#1_1 -1110001#0_0 -1110001#0_1 1110000#0_0 1110000#0_1 :1110000_w1_0 :1110000_w2_0 :1110000_w0_0" intLanes=":1110000_0_0 :1110000_6_0 :1110000_2_0 :1110000_3_0 :1110000_7_0 :1110000_5_0 :1110000_c0_0 :1110000_c1_0 :1110000_c2_0" shape="150.45,145.24 150.65,132.84 149.89,132.68 149.69,132.49 149.61,132.22 149.65,131.88 149.81,131.47 140.46,126.92 138.74,130.09 137.99,131.20 137.31,131.99 136.70,132.46 136.17,132.61 135.97,145.01">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="1110001" type="priority" x="184.93" y="139.59" incLanes="-1110000#2_0 -1110000#2_1 1110000#1_0 1110000#1_1 :1110001_w1_0 :1110001_w0_0" intLanes=":1110001_0_0 :1110001_1_0 :1110001_c0_0 :1110001_c1_0" shape="186.83,145.82 187.03,133.42 183.03,133.36 182.83,145.76">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1110002" type="dead_end" x="0.00" y="136.61" incLanes="-1110000#0_0 -1110000#0_1" intLanes="" shape="0.00,136.61 -0.10,142.81 0.00,136.61"/>
    <junction id="1110003" type="dead_end" x="280.82" y="141.14" incLanes="1110000#2_0 1110000#2_1" intLanes="" shape="280.82,141.14 280.92,134.94 280.82,141.14"/>
    <junction id="1110005" type="priority" x="190.60" y="35.97" incLanes="-1110001#1_0 -1110001#1_1 1110001#0_0 1110001#0_1 :1110005_w1_0 :1110005_w0_0" intLanes=":1110005_0_0 :1110005_1_0 :1110005_c0_0 :1110005_c1_0" shape="196.15,36.45 186.80,31.89 185.05,35.49 194.40,40.05">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1110006" type="dead_end" x="208.15" y="0.00" incLanes="1110001#1_0 1110001#1_1" intLanes="" shape="208.15,0.00 203.48,-2.28 208.15,0.00"/>

    <junction id=":1110000_6_0" type="internal" x="145.64" y="139.85" incLanes=":1110000_1_0 1110000#0_1" intLanes=":1110000_3_0 :1110000_4_0 :1110000_5_0 :1110000_c0_0 :1110000_c1_0"/>
    <junction id=":1110000_7_0" type="internal" x="141.78" y="132.01" incLanes=":1110000_4_0" intLanes=":1110000_1_0 :1110000_c1_0 :1110000_c2_0"/>

    <connection from="-1110000#1" to="-1110000#0" fromLane="1" toLane="1" via=":1110000_0_0" dir="s" state="M"/>
    <connection from="-1110000#1" to="1110001#0" fromLane="1" toLane="1" via=":1110000_1_0" dir="l" state="m"/>
    <connection from="-1110000#2" to="-1110000#1" fromLane="1" toLane="1" via=":1110001_0_0" dir="s" state="M"/>
    <connection from="-1110001#0" to="1110000#1" fromLane="1" toLane="1" via=":1110000_2_0" dir="r" state="m"/>
    <connection from="-1110001#0" to="-1110000#0" fromLane="1" toLane="1" via=":1110000_3_0" dir="l" state="m"/>
    <connection from="-1110001#1" to="-1110001#0" fromLane="1" toLane="1" via=":1110005_0_0" dir="s" state="M"/>
    <connection from="1110000#0" to="1110001#0" fromLane="1" toLane="1" via=":1110000_4_0" dir="r" state="m"/>
    <connection from="1110000#0" to="1110000#1" fromLane="1" toLane="1" via=":1110000_5_0" dir="s" state="M"/>
    <connection from="1110000#1" to="1110000#2" fromLane="1" toLane="1" via=":1110001_1_0" dir="s" state="M"/>
    <connection from="1110001#0" to="1110001#1" fromLane="1" toLane="1" via=":1110005_1_0" dir="s" state="M"/>

    <connection from=":1110000_0" to="-1110000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1110000_1" to="1110001#0" fromLane="0" toLane="1" via=":1110000_6_0" dir="l" state="m"/>
    <connection from=":1110000_6" to="1110001#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1110000_2" to="1110000#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1110000_3" to="-1110000#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1110000_4" to="1110001#0" fromLane="0" toLane="1" via=":1110000_7_0" dir="r" state="m"/>
    <connection from=":1110000_7" to="1110001#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1110000_5" to="1110000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1110001_0" to="-1110000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1110001_1" to="1110000#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1110005_0" to="-1110001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1110005_1" to="1110001#1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1110000_c0" to=":1110000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1110000_c1" to=":1110000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1110000_c2" to=":1110000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1110000_w0" to=":1110000_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1110000_w0" to="-1110000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1110000#1" to=":1110000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1110000_w1" to=":1110000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1110000_w1" to="1110000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1110001#0" to=":1110000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1110000_w2" to=":1110000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1110000_w2" to="1110001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1110000#0" to=":1110000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1110001_c0" to=":1110001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1110001_c1" to=":1110001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1110001_w0" to=":1110001_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1110001_w0" to="-1110000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1110000#2" to=":1110001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1110001_w1" to=":1110001_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1110001_w1" to="1110000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1110000#1" to=":1110001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1110002_w0" to="1110000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1110000#0" to=":1110002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1110003_w0" to="-1110000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1110000#2" to=":1110003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1110005_c0" to=":1110005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1110005_c1" to=":1110005_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1110005_w0" to=":1110005_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1110005_w0" to="-1110001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1110001#1" to=":1110005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1110005_w1" to=":1110005_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1110005_w1" to="1110001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1110001#0" to=":1110005_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1110006_w0" to="-1110001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1110001#1" to=":1110006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
