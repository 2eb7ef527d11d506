<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_street_07, osm/parma.osm cropped to bbox 10.3260610,44.8106500,10.3298660,44.8133500, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604865.19,-4962887.91" convBoundary="0.00,0.00,280.83,72.25" origBoundary="10.326188,44.811685,10.329739,44.812315" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1060000_0" function="internal">
        <lane id=":1060000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="141.73,39.23 138.61,36.73"/>
    </edge>
    <edge id=":1060000_1" function="internal">
        <lane id=":1060000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="140.61,34.23 143.73,36.74"/>
    </edge>
    <edge id=":1060000_c0" function="crossing" crossingEdges="1060000#1 -1060000#1">
        <lane id=":1060000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="143.17,34.24 139.17,39.22" outlineShape="144.73,35.49 140.73,40.48 137.61,37.97 140.73,40.48 137.61,37.97 141.61,32.98 144.73,35.49"/>
    </edge>
    <edge id=":1060000_c1" function="crossing" crossingEdges="-1060000#0 1060000#0">
        <lane id=":1060000_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="139.17,39.23 143.17,34.23" outlineShape="137.61,37.97 141.67,32.91 144.73,35.49 146.61,33.15 143.48,30.64 141.61,32.98 144.73,35.48 140.73,40.48 139.47,42.04 140.73,40.48"/>
    </edge>
    <edge id=":1060000_w0" function="walkingarea">
        <lane id=":1060000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="140.73,40.48 137.61,37.98 135.73,40.32 138.85,42.82 140.73,40.48 137.61,37.97"/>
    </edge>
    <edge id=":1060000_w1" function="walkingarea">
        <lane id=":1060000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="141.61,32.98 144.73,35.49 146.61,33.15 143.48,30.64 141.61,32.98 144.73,35.48"/>
    </edge>
    <edge id=":1060001_w0" function="walkingarea">
        <lane id=":1060001_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="-1.92,31.27 -3.72,28.87 3.72,38.79 1.92,36.39"/>
    </edge>
    <edge id=":1060029_w0" function="walkingarea">
        <lane id=":1060029_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="282.75,40.98 284.55,43.38 277.11,33.46 278.91,35.86"/>
    </edge>

    <edge id="-1060000#0" from="1060000" to="1060001" name="Via street 07 1" priority="10" type="highway.tertiary" shape="141.17,36.73 140.42,36.13 130.51,28.18 120.60,20.63 110.68,13.82 100.74,8.12 90.78,3.79 80.79,1.04 70.78,0.00 60.73,0.71 50.66,3.14 40.57,7.14 30.44,12.51 20.31,18.99 10.15,26.21 0.00,33.83">
        <lane id="-1060000#0_0" index="0" allow="pedestrian" speed="13.89" length="154.67" width="3.00" shape="136.67,39.15 127.61,31.88 117.84,24.44 108.18,17.80 98.63,12.33 89.21,8.23 79.92,5.67 70.70,4.72 61.45,5.37 52.08,7.63 42.54,11.41 32.81,16.57 22.94,22.89 12.92,30.01 2.82,37.59"/>
        <lane id="-1060000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="154.67" shape="138.61,36.73 129.52,29.44 119.66,21.93 109.83,15.18 100.02,9.55 90.25,5.30 80.49,2.62 70.75,1.61 60.98,2.30 51.14,4.67 41.24,8.59 31.25,13.89 21.21,20.32 11.09,27.50 0.96,35.11"/>
    </edge>
    <edge id="-1060000#1" from="1060029" to="1060000" name="Via street 07 1" priority="10" type="highway.tertiary" shape="280.83,38.42 270.67,46.05 260.52,53.27 250.38,59.75 240.26,65.12 230.16,69.12 220.10,71.54 210.05,72.25 200.03,71.21 190.04,68.46 180.08,64.13 170.15,58.44 160.22,51.63 150.32,44.08 141.17,36.73">
        <lane id="-1060000#1_0" index="0" allow="pedestrian" speed="13.89" length="161.07" width="3.00" shape="283.65,42.18 273.44,49.84 263.15,57.17 252.75,63.81 242.23,69.39 231.58,73.61 220.82,76.20 209.97,76.97 199.16,75.84 188.47,72.90 177.97,68.34 167.65,62.42 157.46,55.44 147.42,47.78 139.79,41.65"/>
        <lane id="-1060000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="161.07" shape="281.79,39.70 271.61,47.34 261.42,54.60 251.19,61.13 240.93,66.57 230.64,70.65 220.35,73.13 210.02,73.86 199.73,72.79 189.51,69.97 179.36,65.56 169.30,59.80 159.28,52.93 149.33,45.34 141.73,39.23"/>
    </edge>
    <edge id="1060000#0" from="1060001" to="1060000" name="Via street 07 1" priority="10" type="highway.tertiary" shape="0.00,33.83 10.15,26.21 20.31,18.99 30.44,12.51 40.57,7.14 50.66,3.14 60.73,0.71 70.78,0.00 80.79,1.04 90.78,3.79 100.74,8.12 110.68,13.82 120.60,20.63 130.51,28.18 140.42,36.13 141.17,36.73">
        <lane id="1060000#0_0" index="0" allow="pedestrian" speed="13.89" length="163.00" width="3.00" shape="-2.82,30.07 7.38,22.41 17.68,15.09 28.07,8.45 38.60,2.87 49.24,-1.35 60.01,-3.95 70.86,-4.72 81.66,-3.59 92.35,-0.65 102.85,3.91 113.18,9.84 123.36,16.82 133.41,24.48 142.55,31.81"/>
        <lane id="1060000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="163.00" shape="-0.96,32.55 9.21,24.92 19.41,17.66 29.63,11.13 39.90,5.69 50.18,1.61 60.48,-0.88 70.81,-1.61 81.09,-0.54 91.31,2.28 101.46,6.69 111.53,12.46 121.54,19.33 131.50,26.92 140.61,34.23"/>
    </edge>
    <edge id="1060000#1" from="1060000" to="1060029" name="Via street 07 1" priority="10" type="highway.tertiary" shape="141.17,36.73 150.32,44.08 160.22,51.63 170.15,58.44 180.08,64.13 190.04,68.46 200.03,71.21 210.05,72.25 220.10,71.54 230.16,69.12 240.26,65.12 250.38,59.75 260.52,53.27 270.67,46.05 280.83,38.42">
        <lane id="1060000#1_0" index="0" allow="pedestrian" speed="13.89" length="152.74" width="3.00" shape="145.67,34.32 153.22,40.38 162.98,47.82 172.65,54.46 182.19,59.92 191.61,64.02 200.90,66.58 210.13,67.53 219.38,66.88 228.74,64.63 238.29,60.85 248.01,55.69 257.89,49.37 267.90,42.26 278.01,34.66"/>
        <lane id="1060000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="152.74" shape="143.73,36.74 151.31,42.82 161.16,50.33 171.00,57.08 180.80,62.70 190.57,66.95 200.33,69.63 210.08,70.64 219.85,69.95 229.68,67.59 239.59,63.67 249.57,58.37 259.62,51.94 269.73,44.76 279.87,37.14"/>
    </edge>

    <junction id="1060000" type="priority" x="141.17" y="36.73" incLanes="-1060000#1_0 -1060000#1_1 1060000#0_0 1060000#0_1 :1060000_w1_0 :1060000_w0_0" intLanes=":1060000_0_0 :1060000_1_0 :1060000_c0_0 :1060000_c1_0" shape="138.85,42.82 146.61,33.15 143.48,30.64 135.74,40.32">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1060001" type="dead_end" x="0.00" y="33.83" incLanes="-1060000#0_0 -1060000#0_1" intLanes="" shape="0.00,33.83 3.72,38.79 0.00,33.83"/>
    <junction id="1060029" type="dead_end" x="280.83" y="38.42" incLanes="1060000#1_0 1060000#1_1" intLanes="" shape="280.83,38.42 277.11,33.46 280.83,38.42"/>

    <connection from="-1060000#1" to="-1060000#0" fromLane="1" toLane="1" via=":1060000_0_0" dir="s" state="M"/>
    <connection from="1060000#0" to="1060000#1" fromLane="1" toLane="1" via=":1060000_1_0" dir="s" state="M"/>

    <connection from=":1060000_0" to="-1060000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1060000_1" to="1060000#1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1060000_c0" to=":1060000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1060000_c1" to=":1060000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1060000_w0" to=":1060000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1060000_w0" to="-1060000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1060000#1" to=":1060000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1060000_w1" to=":1060000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1060000_w1" to="1060000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1060000#0" to=":1060000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1060001_w0" to="1060000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1060000#0" to=":1060001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1060029_w0" to="-1060000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1060000#1" to=":1060029_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
