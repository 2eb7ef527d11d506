<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_street_02, osm/parma.osm cropped to bbox 10.2994250,44.8106500,10.3032300,44.8133500, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-602795.67,-4962858.32" convBoundary="0.00,0.00,208.46,61.63" origBoundary="10.300009,44.811730,10.302645,44.812270" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="2.00"/>

    <edge id=":1010000_0" function="internal">
        <lane id=":1010000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.01" shape="97.54,62.92 93.54,62.69"/>
    </edge>
    <edge id=":1010000_1" function="internal">
        <lane id=":1010000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="3.99" shape="93.73,59.49 97.71,59.72"/>
    </edge>
    <edge id=":1010000_c0" function="crossing" crossingEdges="1010000#1 -1010000#1">
        <lane id=":1010000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="95.81,58.01 95.45,64.41" outlineShape="97.79,58.32 97.45,64.61 93.46,64.29 93.33,66.28 97.34,66.51 97.45,64.51 93.46,64.29 93.81,57.93 97.80,58.12 97.91,56.13 94.02,55.90 93.75,57.88 93.93,58.02 97.92,58.33"/>
    </edge>
    <edge id=":1010000_c1" function="crossing" crossingEdges="-1010000#0 1010000#0">
        <lane id=":1010000_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.24" width="4.00" shape="95.44,64.40 95.93,58.18" outlineShape="93.45,64.25 93.93,58.02 97.92,58.33 97.44,64.51"/>
    </edge>
    <edge id=":1010000_w0" function="walkingarea">
        <lane id=":1010000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.17" width="4.00" shape="97.44,64.56 93.45,64.29 93.33,66.28 97.34,66.51 97.45,64.51 93.46,64.30"/>
    </edge>
    <edge id=":1010000_w1" function="walkingarea">
        <lane id=":1010000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.21" width="4.00" shape="93.81,57.91 97.80,58.12 97.91,56.13 94.02,55.90 93.75,57.88 93.93,58.02 97.92,58.33"/>
    </edge>
    <edge id=":1010001_w0" function="walkingarea">
        <lane id=":1010001_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="2.73,-1.67 4.43,-2.72 -4.43,2.72 -2.73,1.67"/>
    </edge>
    <edge id=":1010027_w0" function="walkingarea">
        <lane id=":1010027_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="211.13,5.10 212.80,6.20 204.12,0.48 205.79,1.58"/>
    </edge>

    <edge id="-1010000#0" from="1010000" to="1010001" name="Via street 02 1" priority="3" type="highway.residential" shape="95.63,61.21 93.59,61.09 83.99,59.78 74.52,57.69 65.25,54.86 56.25,51.28 47.56,47.01 39.24,42.04 31.36,36.42 23.94,30.19 17.06,23.40 10.74,16.06 5.05,8.24 0.00,0.00">
        <lane id="-1010000#0_0" index="0" allow="pedestrian" speed="8.33" length="119.03" width="2.00" shape="93.39,65.29 93.18,65.27 83.25,63.92 73.45,61.76 63.86,58.83 54.55,55.12 45.55,50.70 36.94,45.56 28.79,39.74 21.11,33.30 13.99,26.27 7.45,18.67 1.56,10.58 -3.58,2.19"/>
        <lane id="-1010000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="119.03" shape="93.54,62.69 93.43,62.68 83.71,61.36 74.11,59.24 64.72,56.37 55.60,52.74 46.80,48.42 38.36,43.38 30.38,37.69 22.86,31.37 15.89,24.49 9.48,17.05 3.72,9.13 -1.36,0.84"/>
    </edge>
    <edge id="-1010000#1" from="1010027" to="1010000" name="Via street 02 1" priority="3" type="highway.residential" shape="208.46,3.34 203.15,11.41 197.20,19.05 190.65,26.17 183.56,32.75 175.96,38.74 167.89,44.10 159.42,48.80 150.59,52.79 141.48,56.08 132.13,58.62 122.60,60.40 112.96,61.40 103.27,61.63 95.63,61.21">
        <lane id="-1010000#1_0" index="0" allow="pedestrian" speed="8.33" length="134.57" width="2.00" shape="211.97,5.65 206.57,13.86 200.41,21.77 193.63,29.14 186.29,35.94 178.43,42.14 170.07,47.69 161.31,52.56 152.17,56.68 142.75,60.09 133.07,62.72 123.20,64.56 113.23,65.59 103.20,65.83 97.40,65.51"/>
        <lane id="-1010000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="134.57" shape="209.80,4.22 204.45,12.34 198.42,20.08 191.78,27.30 184.60,33.97 176.90,40.04 168.72,45.47 160.14,50.23 151.19,54.27 141.96,57.61 132.49,60.18 122.83,61.98 113.06,63.00 103.25,63.23 97.54,62.92"/>
    </edge>
    <edge id="1010000#0" from="1010001" to="1010000" name="Via street 02 1" priority="3" type="highway.residential" shape="0.00,0.00 5.05,8.24 10.74,16.06 17.06,23.40 23.94,30.19 31.36,36.42 39.24,42.04 47.56,47.01 56.25,51.28 65.25,54.86 74.52,57.69 83.99,59.78 93.59,61.09 95.63,61.21">
        <lane id="1010000#0_0" index="0" allow="pedestrian" speed="8.33" length="113.45" width="2.00" shape="3.58,-2.19 8.54,5.90 14.03,13.45 20.13,20.53 26.77,27.08 33.93,33.10 41.54,38.52 49.57,43.32 57.95,47.44 66.64,50.89 75.59,53.62 84.73,55.64 93.88,56.89"/>
        <lane id="1010000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="113.45" shape="1.36,-0.84 6.38,7.35 12.00,15.07 18.23,22.31 25.02,29.01 32.34,35.15 40.12,40.70 48.32,45.60 56.90,49.82 65.78,53.35 74.93,56.14 84.27,58.20 93.73,59.49"/>
    </edge>
    <edge id="1010000#1" from="1010000" to="1010027" name="Via street 02 1" priority="3" type="highway.residential" shape="95.63,61.21 103.27,61.63 112.96,61.40 122.60,60.40 132.13,58.62 141.48,56.08 150.59,52.79 159.42,48.80 167.89,44.10 175.96,38.74 183.56,32.75 190.65,26.17 197.20,19.05 203.15,11.41 208.46,3.34">
        <lane id="1010000#1_0" index="0" allow="pedestrian" speed="8.33" length="128.51" width="2.00" shape="97.86,57.13 103.34,57.43 112.69,57.21 122.00,56.24 131.19,54.52 140.21,52.07 149.01,48.90 157.53,45.04 165.71,40.51 173.49,35.34 180.83,29.56 187.67,23.20 193.99,16.33 199.73,8.96 204.95,1.03"/>
        <lane id="1010000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="128.51" shape="97.71,59.72 103.29,60.03 112.86,59.80 122.37,58.82 131.77,57.06 141.00,54.55 149.99,51.31 158.70,47.37 167.06,42.73 175.02,37.44 182.52,31.53 189.52,25.04 195.98,18.02 201.85,10.48 207.12,2.46"/>
    </edge>

    <junction id="1010000" type="priority" x="95.63" y="61.21" incLanes="-1010000#1_0 -1010000#1_1 1010000#0_0 1010000#0_1 :1010000_w1_0 :1010000_w0_0" intLanes=":1010000_0_0 :1010000_1_0 :1010000_c0_0 :1010000_c1_0" shape="97.34,66.51 97.91,56.13 93.94,55.89 93.33,66.28">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1010001" type="dead_end" x="0.00" y="0.00" incLanes="-1010000#0_0 -1010000#0_1" intLanes="" shape="-0.00,-0.00 -4.43,2.72 -0.00,-0.00"/>
    <junction id="1010027" type="dead_end" x="208.46" y="3.34" incLanes="1010000#1_0 1010000#1_1" intLanes="" shape="208.46,3.34 204.12,0.48 208.46,3.34"/>

    <connection from="-1010000#1" to="-1010000#0" fromLane="1" toLane="1" via=":1010000_0_0" dir="s" state="M"/>
    <connection from="1010000#0" to="1010000#1" fromLane="1" toLane="1" via=":1010000_1_0" dir="s" state="M"/>

    <connection from=":1010000_0" to="-1010000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1010000_1" to="1010000#1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1010000_c0" to=":1010000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1010000_c1" to=":1010000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1010000_w0" to=":1010000_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1010000_w0" to="-1010000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1010000#1" to=":1010000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1010000_w1" to=":1010000_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1010000_w1" to="1010000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1010000#0" to=":1010000_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1010001_w0" to="1010000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1010000#0" to=":1010001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1010027_w0" to="-1010000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1010000#1" to=":1010027_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
