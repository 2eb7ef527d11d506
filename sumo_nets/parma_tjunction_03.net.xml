<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_tjunction_03, osm/parma.osm cropped to bbox 10.3047520,44.8068710,10.3085570,44.8095700, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.join tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-603186.99,-4962336.98" convBoundary="0.00,0.00,280.83,142.19" origBoundary="10.304879,44.806961,10.308430,44.808221" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="2.00"/>
    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1100000_0" function="internal">
        <lane id=":1100000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="147.04,144.84 133.64,144.62"/>
        <lane id=":1100000_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="147.09,141.64 133.69,141.42"/>
    </edge>
    <edge id=":1100000_2" function="internal">
        <lane id=":1100000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.69" length="3.42" shape="147.09,141.64 143.75,140.86"/>
    </edge>
    <edge id=":1100000_8" function="internal">
        <lane id=":1100000_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.69" length="13.49" shape="143.75,140.86 143.47,140.80 140.91,138.41 139.42,134.48 138.99,129.00"/>
    </edge>
    <edge id=":1100000_3" function="internal">
        <lane id=":1100000_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="9.05" shape="142.19,129.05 142.46,131.73 143.39,133.65 144.97,134.82 147.19,135.24"/>
    </edge>
    <edge id=":1100000_4" function="internal">
        <lane id=":1100000_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.69" length="16.91" shape="142.19,129.05 141.58,134.51 139.96,138.40 137.33,140.70 133.69,141.42"/>
    </edge>
    <edge id=":1100000_5" function="internal">
        <lane id=":1100000_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.87" shape="133.79,135.02 136.03,134.68 137.64,133.56 137.94,132.99"/>
    </edge>
    <edge id=":1100000_6" function="internal">
        <lane id=":1100000_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="133.79,135.02 147.19,135.24"/>
        <lane id=":1100000_6_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="13.40" shape="133.74,138.22 147.14,138.44"/>
    </edge>
    <edge id=":1100000_9" function="internal">
        <lane id=":1100000_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="4.18" shape="137.94,132.99 138.63,131.67 138.99,129.00"/>
    </edge>
    <edge id=":1100000_c0" function="crossing" crossingEdges="1100000#1 -1100000#1">
        <lane id=":1100000_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="145.22,133.61 145.01,146.40" outlineShape="147.22,133.64 147.01,146.44 143.01,146.37 143.22,133.57 144.09,131.37 144.14,131.59 144.61,132.47 145.28,133.11 146.15,133.50"/>
    </edge>
    <edge id=":1100000_c1" function="crossing" crossingEdges="1100001 -1100001">
        <lane id=":1100000_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.36,130.98 143.76,131.08" outlineShape="137.39,128.98 143.79,129.08 143.86,130.45 144.14,131.59 144.61,132.47 145.27,133.10 135.77,132.95 136.46,132.34 136.96,131.47 137.27,130.35"/>
    </edge>
    <edge id=":1100000_c2" function="crossing" crossingEdges="-1100000#0 1100000#0">
        <lane id=":1100000_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="135.61,146.25 135.82,133.46" outlineShape="133.61,146.22 133.82,133.42 133.82,133.32 133.82,133.42 134.89,133.32 135.77,132.95 136.46,132.34 136.96,131.47 137.02,131.26 137.82,133.49 137.61,146.29 133.61,146.22 133.61,146.32"/>
    </edge>
    <edge id=":1100000_w0" function="walkingarea">
        <lane id=":1100000_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.47" width="4.00" shape="137.61,146.29 133.61,146.22 133.56,149.22 146.96,149.44 147.01,146.44 143.01,146.37"/>
    </edge>
    <edge id=":1100000_w1" function="walkingarea">
        <lane id=":1100000_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="147.22,133.64 147.26,130.64 145.79,129.11 143.79,129.07 143.86,130.45 144.14,131.59 144.61,132.47 145.28,133.11 146.15,133.50"/>
    </edge>
    <edge id=":1100000_w2" function="walkingarea">
        <lane id=":1100000_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="137.39,128.98 135.39,128.95 133.87,130.42 133.82,133.42 134.89,133.32 135.77,132.95 136.46,132.34 136.96,131.47 137.27,130.35"/>
    </edge>
    <edge id=":1100001_w0" function="walkingarea">
        <lane id=":1100001_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="0.10,131.28 0.15,128.28 -0.15,147.08 -0.10,144.08"/>
    </edge>
    <edge id=":1100002_w0" function="walkingarea">
        <lane id=":1100002_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="280.73,148.59 280.68,151.59 280.98,132.79 280.93,135.79"/>
    </edge>
    <edge id=":1100004_w0" function="walkingarea">
        <lane id=":1100004_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="145.87,0.05 147.87,0.08 137.47,-0.08 139.47,-0.05"/>
    </edge>

    <edge id="-1100000#0" from="1100000" to="1100001" name="Via tjunction 03 1" priority="11" type="highway.secondary">
        <lane id="-1100000#0_0" index="0" allow="pedestrian" speed="13.89" length="133.73" width="3.00" shape="133.59,147.72 -0.13,145.58"/>
        <lane id="-1100000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="133.73" shape="133.64,144.62 -0.08,142.48"/>
        <lane id="-1100000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="133.73" shape="133.69,141.42 -0.03,139.28"/>
    </edge>
    <edge id="-1100000#1" from="1100002" to="1100000" name="Via tjunction 03 1" priority="11" type="highway.secondary">
        <lane id="-1100000#1_0" index="0" allow="pedestrian" speed="13.89" length="133.73" width="3.00" shape="280.70,150.09 146.99,147.94"/>
        <lane id="-1100000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="133.73" shape="280.75,146.99 147.04,144.84"/>
        <lane id="-1100000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="133.73" shape="280.80,143.79 147.09,141.64"/>
    </edge>
    <edge id="-1100001" from="1100004" to="1100000" name="Via tjunction 03 2" priority="3" type="highway.residential" shape="142.67,0.00 140.51,133.94 140.42,139.93">
        <lane id="-1100001_0" index="0" allow="pedestrian" speed="8.33" length="129.04" width="2.00" shape="146.87,0.07 144.79,129.09"/>
        <lane id="-1100001_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="129.04" shape="144.27,0.03 142.19,129.05"/>
    </edge>
    <edge id="1100000#0" from="1100001" to="1100000" name="Via tjunction 03 1" priority="11" type="highway.secondary">
        <lane id="1100000#0_0" index="0" allow="pedestrian" speed="13.89" length="133.73" width="3.00" shape="0.13,129.78 133.84,131.92"/>
        <lane id="1100000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="133.73" shape="0.08,132.88 133.79,135.02"/>
        <lane id="1100000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="133.73" shape="0.03,136.08 133.74,138.22"/>
    </edge>
    <edge id="1100000#1" from="1100000" to="1100002" name="Via tjunction 03 1" priority="11" type="highway.secondary">
        <lane id="1100000#1_0" index="0" allow="pedestrian" speed="13.89" length="133.73" width="3.00" shape="147.24,132.14 280.96,134.29"/>
        <lane id="1100000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="133.73" shape="147.19,135.24 280.91,137.39"/>
        <lane id="1100000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="133.73" shape="147.14,138.44 280.86,140.59"/>
    </edge>
    <edge id="1100001" from="1100000" to="1100004" name="Via tjunction 03 2" priority="3" type="highway.residential" shape="140.42,139.93 140.51,133.94 142.67,0.00">
        <lane id="1100001_0" index="0" allow="pedestrian" speed="8.33" length="129.05" width="2.00" shape="136.39,128.96 138.47,-0.07"/>
        <lane id="1100001_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="129.05" shape="138.99,129.00 141.07,-0.03"/>
    </edge>

    <junction id="1100000" type="priority" x="140.42" y="139.93" incLanes="-1100000#1_0 -1100000#1_1 -1100000#1_2 -1100001_0 -1100001_1 1100000#0_0 1100000#0_1 1100000#0_2 :1100000_w1_0 :1100000_w2_0 :1100000_w0_0" intLanes=":1100000_0_0 :1100000_0_1 :1100000_8_0 :1100000_3_0 :1100000_4_0 :1100000_9_0 :1100000_6_0 :1100000_6_1 :1100000_c0_0 :1100000_c1_0 :1100000_c2_0" shape="146.96,149.44 147.26,130.64 146.43,130.46 146.15,130.24 145.94,129.95 145.82,129.57 145.79,129.10 135.39,128.95 135.21,129.78 135.00,130.07 134.70,130.27 134.32,130.39 133.87,130.42 133.56,149.22">
        <request index="0"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="1"  response="00000000000" foes="10100010000" cont="0"/>
        <request index="2"  response="01011100000" foes="01111110000" cont="1"/>
        <request index="3"  response="00111000000" foes="01111000000" cont="0"/>
        <request index="4"  response="10011000111" foes="11011000111" cont="0"/>
        <request index="5"  response="01000000000" foes="11000000100" cont="1"/>
        <request index="6"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="7"  response="00000000000" foes="10100011100" cont="0"/>
        <request index="8"  response="00011000111" foes="00011001111" cont="0"/>
        <request index="9"  response="00000011000" foes="00000111100" cont="0"/>
        <request index="10" response="00011100011" foes="00011110011" cont="0"/>
    </junction>
    <junction id="1100001" type="dead_end" x="0.00" y="137.68" incLanes="-1100000#0_0 -1100000#0_1 -1100000#0_2" intLanes="" shape="0.00,137.68 -0.15,147.08 0.00,137.68"/>
    <junction id="1100002" type="dead_end" x="280.83" y="142.19" incLanes="1100000#1_0 1100000#1_1 1100000#1_2" intLanes="" shape="280.83,142.19 280.98,132.79 280.83,142.19"/>
    <junction id="1100004" type="dead_end" x="142.67" y="0.00" incLanes="1100001_0 1100001_1" intLanes="" shape="142.67,0.00 137.47,-0.08 142.67,-0.00"/>

    <junction id=":1100000_8_0" type="internal" x="143.75" y="140.86" incLanes=":1100000_2_0 1100000#0_1 1100000#0_2" intLanes=":1100000_4_0 :1100000_5_0 :1100000_6_0 :1100000_6_1 :1100000_c0_0 :1100000_c1_0"/>
    <junction id=":1100000_9_0" type="internal" x="137.94" y="132.99" incLanes=":1100000_5_0" intLanes=":1100000_2_0 :1100000_c1_0 :1100000_c2_0"/>

    <connection from="-1100000#1" to="-1100000#0" fromLane="1" toLane="1" via=":1100000_0_0" dir="s" state="M"/>
    <connection from="-1100000#1" to="-1100000#0" fromLane="2" toLane="2" via=":1100000_0_1" dir="s" state="M"/>
    <connection from="-1100000#1" to="1100001" fromLane="2" toLane="1" via=":1100000_2_0" dir="l" state="m"/>
    <connection from="-1100001" to="1100000#1" fromLane="1" toLane="1" via=":1100000_3_0" dir="r" state="m"/>
    <connection from="-1100001" to="-1100000#0" fromLane="1" toLane="2" via=":1100000_4_0" dir="l" state="m"/>
    <connection from="1100000#0" to="1100001" fromLane="1" toLane="1" via=":1100000_5_0" dir="r" state="m"/>
    <connection from="1100000#0" to="1100000#1" fromLane="1" toLane="1" via=":1100000_6_0" dir="s" state="M"/>
    <connection from="1100000#0" to="1100000#1" fromLane="2" toLane="2" via=":1100000_6_1" dir="s" state="M"/>

    <connection from=":1100000_0" to="-1100000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1100000_0" to="-1100000#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1100000_2" to="1100001" fromLane="0" toLane="1" via=":1100000_8_0" dir="l" state="m"/>
    <connection from=":1100000_8" to="1100001" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1100000_3" to="1100000#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1100000_4" to="-1100000#0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":1100000_5" to="1100001" fromLane="0" toLane="1" via=":1100000_9_0" dir="r" state="m"/>
    <connection from=":1100000_9" to="1100001" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1100000_6" to="1100000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1100000_6" to="1100000#1" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":1100000_c0" to=":1100000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100000_c1" to=":1100000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100000_c2" to=":1100000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100000_w0" to=":1100000_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1100000_w0" to="-1100000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1100000#1" to=":1100000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100000_w1" to=":1100000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1100000_w1" to="1100000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1100001" to=":1100000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100000_w2" to=":1100000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1100000_w2" to="1100001" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1100000#0" to=":1100000_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100001_w0" to="1100000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1100000#0" to=":1100001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100002_w0" to="-1100000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1100000#1" to=":1100002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1100004_w0" to="-1100001" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1100001" to=":1100004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
