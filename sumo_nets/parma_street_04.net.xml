<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_street_04, osm/parma.osm cropped to bbox 10.3100790,44.8106500,10.3138840,44.8133500, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-603603.56,-4962861.30" convBoundary="0.00,0.00,277.95,82.20" origBoundary="10.310224,44.811640,10.313739,44.812360" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1030000_0" function="internal">
        <lane id=":1030000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="231.17,59.81 227.79,61.96"/>
        <lane id=":1030000_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="229.45,57.11 226.07,59.26"/>
    </edge>
    <edge id=":1030000_2" function="internal">
        <lane id=":1030000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="222.63,53.87 226.00,51.72"/>
        <lane id=":1030000_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="224.35,56.56 227.73,54.42"/>
    </edge>
    <edge id=":1030000_c0" function="crossing" crossingEdges="1030000#1 -1030000#1">
        <lane id=":1030000_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="223.46,51.45 230.34,62.23" outlineShape="225.14,50.37 232.08,61.24 228.66,63.31 230.26,65.84 233.64,63.69 232.03,61.16 228.66,63.31 221.77,52.52 220.70,50.83 221.78,52.52"/>
    </edge>
    <edge id=":1030000_c1" function="crossing" crossingEdges="-1030000#0 1030000#0">
        <lane id=":1030000_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="230.34,62.24 223.46,51.44" outlineShape="228.65,63.31 221.78,52.52 225.09,50.29 223.53,47.84 220.16,49.99 221.78,52.52 225.15,50.37 221.77,52.52 225.15,50.37 232.02,61.16 228.65,63.31 228.70,63.40"/>
    </edge>
    <edge id=":1030000_w0" function="walkingarea">
        <lane id=":1030000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="232.02,61.16 228.65,63.31 230.26,65.84 233.64,63.69 232.03,61.16 228.66,63.31"/>
    </edge>
    <edge id=":1030000_w1" function="walkingarea">
        <lane id=":1030000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="221.77,52.52 225.14,50.37 223.53,47.84 220.16,49.99 221.78,52.52 225.15,50.37"/>
    </edge>
    <edge id=":1030001_w0" function="walkingarea">
        <lane id=":1030001_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="5.49,-3.29 8.06,-4.83 -8.06,4.83 -5.49,3.29"/>
    </edge>
    <edge id=":1030035_w0" function="walkingarea">
        <lane id=":1030035_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="283.33,7.96 285.85,9.58 270.05,-0.60 272.57,1.02"/>
    </edge>

    <edge id="-1030000#0" from="1030000" to="1030001" name="Via street 04 1" priority="11" type="highway.secondary" shape="226.90,56.84 222.55,59.61 213.91,64.40 204.99,68.64 195.83,72.34 186.46,75.46 176.91,78.00 167.22,79.95 157.43,81.31 147.57,82.06 137.69,82.20 127.81,81.74 117.99,80.67 108.25,79.00 98.63,76.74 89.16,73.89 79.89,70.47 70.86,66.48 62.08,61.95 53.59,56.89 45.44,51.31 37.65,45.25 30.25,38.72 23.26,31.74 16.72,24.36 10.66,16.58 5.07,8.46 0.00,0.00">
        <lane id="-1030000#0_0" index="0" allow="pedestrian" speed="13.89" length="267.58" width="3.00" shape="229.46,64.58 226.59,66.40 217.52,71.43 208.17,75.88 198.56,79.76 188.73,83.03 178.71,85.70 168.54,87.74 158.27,89.17 147.93,89.96 137.56,90.10 127.20,89.62 116.89,88.50 106.68,86.75 96.59,84.37 86.65,81.39 76.92,77.80 67.45,73.61 58.24,68.86 49.33,63.55 40.78,57.69 32.61,51.34 24.84,44.48 17.51,37.16 10.64,29.41 4.28,21.25 -1.58,12.73 -6.78,4.06"/>
        <lane id="-1030000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="267.58" shape="227.79,61.96 225.01,63.74 216.11,68.67 206.92,73.04 197.49,76.85 187.84,80.06 178.00,82.68 168.02,84.68 157.94,86.08 147.79,86.86 137.61,87.00 127.44,86.53 117.32,85.43 107.29,83.71 97.39,81.38 87.64,78.44 78.09,74.92 68.79,70.81 59.75,66.15 51.00,60.94 42.61,55.19 34.59,48.95 26.96,42.22 19.76,35.03 13.03,27.43 6.79,19.42 1.03,11.06 -4.12,2.47"/>
        <lane id="-1030000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="267.58" shape="226.07,59.26 223.37,60.99 214.64,65.82 205.63,70.11 196.38,73.84 186.92,76.99 177.27,79.56 167.49,81.53 157.60,82.90 147.64,83.66 137.66,83.80 127.69,83.34 117.77,82.26 107.93,80.57 98.22,78.29 88.65,75.41 79.29,71.95 70.17,67.92 61.30,63.35 52.73,58.24 44.50,52.60 36.63,46.48 29.15,39.89 22.09,32.84 15.49,25.38 9.37,17.53 3.72,9.33 -1.37,0.82"/>
    </edge>
    <edge id="-1030000#1" from="1030035" to="1030000" name="Via street 04 1" priority="11" type="highway.secondary" shape="277.95,4.49 272.61,12.78 266.77,20.72 260.45,28.29 253.67,35.46 246.47,42.21 238.86,48.50 230.88,54.30 226.90,56.84">
        <lane id="-1030000#1_0" index="0" allow="pedestrian" speed="13.89" length="73.83" width="3.00" shape="284.59,8.77 279.12,17.26 272.99,25.60 266.36,33.54 259.25,41.06 251.69,48.14 243.70,54.75 235.33,60.83 232.84,62.42"/>
        <lane id="-1030000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="73.83" shape="281.99,7.09 276.56,15.50 270.55,23.68 264.04,31.48 257.06,38.86 249.64,45.81 241.80,52.29 233.58,58.27 231.17,59.81"/>
        <lane id="-1030000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="73.83" shape="279.30,5.36 273.93,13.69 268.03,21.71 261.65,29.35 254.80,36.59 247.53,43.41 239.84,49.76 231.78,55.62 229.45,57.11"/>
    </edge>
    <edge id="1030000#0" from="1030001" to="1030000" name="Via street 04 1" priority="11" type="highway.secondary" shape="0.00,0.00 5.07,8.46 10.66,16.58 16.72,24.36 23.26,31.74 30.25,38.72 37.65,45.25 45.44,51.31 53.59,56.89 62.08,61.95 70.86,66.48 79.89,70.47 89.16,73.89 98.63,76.74 108.25,79.00 117.99,80.67 127.81,81.74 137.69,82.20 147.57,82.06 157.43,81.31 167.22,79.95 176.91,78.00 186.46,75.46 195.83,72.34 204.99,68.64 213.91,64.40 222.55,59.61 226.90,56.84">
        <lane id="1030000#0_0" index="0" allow="pedestrian" speed="13.89" length="252.34" width="3.00" shape="6.78,-4.06 11.72,4.19 17.04,11.91 22.80,19.31 29.01,26.32 35.66,32.96 42.69,39.16 50.10,44.93 57.85,50.23 65.92,55.04 74.27,59.35 82.86,63.14 91.67,66.39 100.67,69.11 109.82,71.25 119.09,72.84 128.42,73.86 137.82,74.30 147.21,74.16 156.59,73.45 165.90,72.16 175.11,70.30 184.19,67.89 193.10,64.92 201.81,61.40 210.30,57.37 218.51,52.82 220.97,51.25"/>
        <lane id="1030000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="252.34" shape="4.12,-2.47 9.11,5.86 14.53,13.74 20.41,21.29 26.76,28.45 33.54,35.22 40.71,41.55 48.27,47.43 56.18,52.84 64.41,57.75 72.93,62.15 81.69,66.02 90.68,69.34 99.87,72.10 109.21,74.29 118.66,75.91 128.18,76.95 137.77,77.40 147.35,77.26 156.92,76.54 166.42,75.22 175.82,73.32 185.08,70.86 194.17,67.83 203.06,64.24 211.71,60.13 220.09,55.48 222.63,53.87"/>
        <lane id="1030000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="252.34" shape="1.37,-0.82 6.42,7.59 11.95,15.63 17.95,23.34 24.43,30.64 31.35,37.55 38.67,44.02 46.38,50.02 54.45,55.54 62.86,60.55 71.55,65.04 80.49,68.99 89.67,72.37 99.04,75.19 108.57,77.43 118.21,79.08 127.93,80.14 137.72,80.60 147.50,80.46 157.26,79.72 166.95,78.37 176.55,76.44 186.00,73.93 195.28,70.84 204.35,67.17 213.18,62.98 221.73,58.23 224.35,56.56"/>
    </edge>
    <edge id="1030000#1" from="1030000" to="1030035" name="Via street 04 1" priority="11" type="highway.secondary" shape="226.90,56.84 230.88,54.30 238.86,48.50 246.47,42.21 253.67,35.46 260.45,28.29 266.77,20.72 272.61,12.78 277.95,4.49">
        <lane id="1030000#1_0" index="0" allow="pedestrian" speed="13.89" length="69.72" width="3.00" shape="224.34,49.10 226.43,47.77 234.02,42.25 241.25,36.28 248.09,29.86 254.54,23.04 260.55,15.84 266.10,8.30 271.31,0.21"/>
        <lane id="1030000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="69.72" shape="226.00,51.72 228.18,50.33 235.92,44.71 243.30,38.61 250.28,32.06 256.86,25.10 262.99,17.76 268.66,10.06 273.91,1.89"/>
        <lane id="1030000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="69.72" shape="227.73,54.42 229.98,52.98 237.88,47.24 245.41,41.01 252.54,34.33 259.25,27.23 265.51,19.73 271.29,11.87 276.60,3.62"/>
    </edge>

    <junction id="1030000" type="priority" x="226.90" y="56.84" incLanes="-1030000#1_0 -1030000#1_1 -1030000#1_2 1030000#0_0 1030000#0_1 1030000#0_2 :1030000_w1_0 :1030000_w0_0" intLanes=":1030000_0_0 :1030000_0_1 :1030000_2_0 :1030000_2_1 :1030000_c0_0 :1030000_c1_0" shape="233.64,63.69 223.53,47.84 220.16,49.99 230.26,65.84">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1030001" type="dead_end" x="0.00" y="0.00" incLanes="-1030000#0_0 -1030000#0_1 -1030000#0_2" intLanes="" shape="0.00,0.00 -8.06,4.83 0.00,0.00"/>
    <junction id="1030035" type="dead_end" x="277.95" y="4.49" incLanes="1030000#1_0 1030000#1_1 1030000#1_2" intLanes="" shape="277.95,4.49 270.05,-0.60 277.95,4.49"/>

    <connection from="-1030000#1" to="-1030000#0" fromLane="1" toLane="1" via=":1030000_0_0" dir="s" state="M"/>
    <connection from="-1030000#1" to="-1030000#0" fromLane="2" toLane="2" via=":1030000_0_1" dir="s" state="M"/>
    <connection from="1030000#0" to="1030000#1" fromLane="1" toLane="1" via=":1030000_2_0" dir="s" state="M"/>
    <connection from="1030000#0" to="1030000#1" fromLane="2" toLane="2" via=":1030000_2_1" dir="s" state="M"/>

    <connection from=":1030000_0" to="-1030000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1030000_0" to="-1030000#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1030000_2" to="1030000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1030000_2" to="1030000#1" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":1030000_c0" to=":1030000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1030000_c1" to=":1030000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1030000_w0" to=":1030000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1030000_w0" to="-1030000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1030000#1" to=":1030000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1030000_w1" to=":1030000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1030000_w1" to="1030000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1030000#0" to=":1030000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1030001_w0" to="1030000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1030000#0" to=":1030001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1030035_w0" to="-1030000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1030000#1" to=":1030035_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
