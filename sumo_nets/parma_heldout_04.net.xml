<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_heldout_04, osm/parma.osm cropped to bbox 10.3913920,44.7648710,10.3951940,44.7675700, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-610118.16,-4957829.62" convBoundary="0.00,0.00,282.50,97.98" origBoundary="10.391519,44.765339,10.395068,44.766221" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.primary" priority="12" numLanes="2" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>
    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1490001_w0" function="walkingarea">
        <lane id=":1490001_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="0.11,86.77 0.16,83.77 -0.16,102.57 -0.11,99.57"/>
    </edge>
    <edge id=":1490002_w0" function="walkingarea">
        <lane id=":1490002_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="280.71,104.38 280.66,107.38 280.98,88.58 280.93,91.58"/>
    </edge>
    <edge id=":1490004_0" function="internal">
        <lane id=":1490004_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="205.62,57.49 202.30,59.72"/>
        <lane id=":1490004_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="203.83,54.83 200.51,57.06"/>
    </edge>
    <edge id=":1490004_2" function="internal">
        <lane id=":1490004_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="196.94,51.75 200.26,49.52"/>
        <lane id=":1490004_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="198.73,54.41 202.05,52.18"/>
    </edge>
    <edge id=":1490004_c0" function="crossing" crossingEdges="1490001#2 -1490001#2">
        <lane id=":1490004_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="197.71,49.31 204.85,59.93" outlineShape="199.37,48.19 206.51,58.81 204.31,62.70 204.87,63.54 208.19,61.30 206.51,58.81 203.19,61.05 206.51,58.81 203.19,61.05 196.05,50.43"/>
    </edge>
    <edge id=":1490004_c1" function="crossing" crossingEdges="-1490001#1 1490001#1">
        <lane id=":1490004_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="204.85,59.93 197.71,49.31" outlineShape="203.19,61.05 195.99,50.34 199.37,48.19 197.69,45.70 194.37,47.94 196.05,50.43 199.37,48.19 206.51,58.81 207.63,60.47 206.51,58.81"/>
    </edge>
    <edge id=":1490004_w0" function="walkingarea">
        <lane id=":1490004_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="206.51,58.81 203.19,61.05 204.87,63.54 208.19,61.30 206.51,58.81 203.19,61.05"/>
    </edge>
    <edge id=":1490004_w1" function="walkingarea">
        <lane id=":1490004_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="196.05,50.43 199.37,48.19 197.69,45.70 194.37,47.94 196.05,50.43 199.37,48.19"/>
    </edge>
    <edge id=":1490005_w0" function="walkingarea">
        <lane id=":1490005_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="286.07,5.31 287.75,7.80 277.25,-7.80 278.93,-5.31"/>
    </edge>
    <edge id=":cluster_1490000_1490003_0" function="internal">
        <lane id=":cluster_1490000_1490003_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.84" shape="171.73,100.91 135.89,100.29"/>
        <lane id=":cluster_1490000_1490003_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.84" shape="171.78,97.71 135.95,97.09"/>
    </edge>
    <edge id=":cluster_1490000_1490003_2" function="internal">
        <lane id=":cluster_1490000_1490003_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.71" length="2.55" shape="171.78,97.71 169.35,96.93"/>
    </edge>
    <edge id=":cluster_1490000_1490003_9" function="internal">
        <lane id=":cluster_1490000_1490003_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.71" length="26.94" shape="169.35,96.93 164.26,95.30 160.33,89.68 160.58,82.84 165.57,76.72"/>
    </edge>
    <edge id=":cluster_1490000_1490003_3" function="internal">
        <lane id=":cluster_1490000_1490003_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.05" length="14.67" shape="169.15,82.03 164.30,85.99 163.14,88.85 165.67,90.63 167.90,90.87"/>
    </edge>
    <edge id=":cluster_1490000_1490003_4" function="internal">
        <lane id=":cluster_1490000_1490003_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.88" shape="169.15,82.03 160.81,88.45 153.48,94.40 145.66,98.73 135.89,100.29"/>
        <lane id=":cluster_1490000_1490003_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="37.88" shape="167.36,79.38 159.31,85.71 152.61,91.47 145.43,95.61 135.95,97.09"/>
    </edge>
    <edge id=":cluster_1490000_1490003_10" function="internal">
        <lane id=":cluster_1490000_1490003_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.05" length="4.02" shape="167.90,90.87 171.89,91.31"/>
    </edge>
    <edge id=":cluster_1490000_1490003_6" function="internal">
        <lane id=":cluster_1490000_1490003_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="29.34" shape="136.06,90.69 144.97,89.38 150.88,85.62 156.31,80.23 160.69,76.62"/>
    </edge>
    <edge id=":cluster_1490000_1490003_7" function="internal">
        <lane id=":cluster_1490000_1490003_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.84" shape="136.06,90.69 171.89,91.31"/>
        <lane id=":cluster_1490000_1490003_7_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.84" shape="136.00,93.89 171.84,94.51"/>
    </edge>
    <edge id=":cluster_1490000_1490003_11" function="internal">
        <lane id=":cluster_1490000_1490003_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.02" shape="160.69,76.62 163.79,74.07"/>
    </edge>
    <edge id=":cluster_1490000_1490003_c0" function="crossing" crossingEdges="1490000#1 -1490000#1">
        <lane id=":cluster_1490000_1490003_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="169.92,89.68 169.70,102.47" outlineShape="171.92,89.61 171.70,102.61 167.70,102.44 167.92,89.64 169.47,86.99 170.04,88.32 170.89,89.31"/>
    </edge>
    <edge id=":cluster_1490000_1490003_c1" function="crossing" crossingEdges="1490001#1 -1490001#1">
        <lane id=":cluster_1490000_1490003_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="161.23,73.86 168.38,84.47" outlineShape="162.89,72.74 170.04,83.36 169.39,84.25 169.22,85.54 169.46,86.98 166.72,85.59 159.57,74.97 159.74,75.22"/>
    </edge>
    <edge id=":cluster_1490000_1490003_c2" function="crossing" crossingEdges="-1490000#0 1490000#0">
        <lane id=":cluster_1490000_1490003_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="137.86,101.93 138.08,89.13" outlineShape="135.86,101.89 136.08,89.10 140.09,88.78 139.86,101.96"/>
    </edge>
    <edge id=":cluster_1490000_1490003_w0" function="walkingarea">
        <lane id=":cluster_1490000_1490003_w0_0" index="0" allow="pedestrian" speed="2.78" length="23.40" width="4.00" shape="139.86,101.96 135.86,101.89 135.81,104.89 171.65,105.51 171.70,102.51 167.70,102.44"/>
    </edge>
    <edge id=":cluster_1490000_1490003_w1" function="walkingarea">
        <lane id=":cluster_1490000_1490003_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.09" width="4.00" shape="171.92,89.71 171.97,86.71 171.71,85.85 170.04,83.36 169.39,84.25 169.22,85.54 169.46,86.98 170.04,88.32 170.89,89.31"/>
    </edge>
    <edge id=":cluster_1490000_1490003_w2" function="walkingarea">
        <lane id=":cluster_1490000_1490003_w2_0" index="0" allow="pedestrian" speed="2.78" length="20.28" width="4.00" shape="162.89,72.74 161.22,70.25 136.13,86.10 136.08,89.10 142.62,88.59 147.12,86.92 150.49,84.31 153.64,80.94 157.47,77.01"/>
    </edge>

    <edge id="-1490000#0" from="cluster_1490000_1490003" to="1490001" name="Via heldout 04 1" priority="12" type="highway.primary" shape="140.41,95.57 0.00,93.17">
        <lane id="-1490000#0_0" index="0" allow="pedestrian" speed="13.89" length="135.99" width="3.00" shape="135.84,103.39 -0.14,101.07"/>
        <lane id="-1490000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="135.99" shape="135.89,100.29 -0.08,97.97"/>
        <lane id="-1490000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="135.99" shape="135.95,97.09 -0.03,94.77"/>
    </edge>
    <edge id="-1490000#1" from="1490002" to="cluster_1490000_1490003" name="Via heldout 04 1" priority="12" type="highway.primary" shape="280.82,97.98 140.41,95.57">
        <lane id="-1490000#1_0" index="0" allow="pedestrian" speed="13.89" length="109.03" width="3.00" shape="280.68,105.88 171.67,104.01"/>
        <lane id="-1490000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="109.03" shape="280.74,102.78 171.73,100.91"/>
        <lane id="-1490000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="109.03" shape="280.79,99.58 171.78,97.71"/>
    </edge>
    <edge id="-1490001#1" from="1490004" to="cluster_1490000_1490003" name="Via heldout 04 2" priority="11" type="highway.secondary" shape="201.28,54.62 152.05,87.75">
        <lane id="-1490001#1_0" index="0" allow="pedestrian" speed="13.89" length="39.96" width="3.00" shape="204.03,62.29 170.88,84.60"/>
        <lane id="-1490001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.96" shape="202.30,59.72 169.15,82.03"/>
        <lane id="-1490001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.96" shape="200.51,57.06 167.36,79.38"/>
    </edge>
    <edge id="-1490001#2" from="1490005" to="1490004" name="Via heldout 04 2" priority="11" type="highway.secondary">
        <lane id="-1490001#2_0" index="0" allow="pedestrian" speed="13.89" length="95.88" width="3.00" shape="286.91,6.56 207.35,60.06"/>
        <lane id="-1490001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="95.88" shape="285.18,3.98 205.62,57.49"/>
        <lane id="-1490001#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="95.88" shape="283.39,1.33 203.83,54.83"/>
    </edge>
    <edge id="1490000#0" from="1490001" to="cluster_1490000_1490003" name="Via heldout 04 1" priority="12" type="highway.primary" shape="0.00,93.17 140.41,95.57">
        <lane id="1490000#0_0" index="0" allow="pedestrian" speed="13.89" length="135.99" width="3.00" shape="0.14,85.27 136.11,87.60"/>
        <lane id="1490000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="135.99" shape="0.08,88.37 136.06,90.69"/>
        <lane id="1490000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="135.99" shape="0.03,91.57 136.00,93.89"/>
    </edge>
    <edge id="1490000#1" from="cluster_1490000_1490003" to="1490002" name="Via heldout 04 1" priority="12" type="highway.primary" shape="140.41,95.57 280.82,97.98">
        <lane id="1490000#1_0" index="0" allow="pedestrian" speed="13.89" length="109.03" width="3.00" shape="171.94,88.21 280.96,90.08"/>
        <lane id="1490000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="109.03" shape="171.89,91.31 280.90,93.18"/>
        <lane id="1490000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="109.03" shape="171.84,94.51 280.85,96.38"/>
    </edge>
    <edge id="1490001#1" from="cluster_1490000_1490003" to="1490004" name="Via heldout 04 2" priority="11" type="highway.secondary" shape="152.05,87.75 201.28,54.62">
        <lane id="1490001#1_0" index="0" allow="pedestrian" speed="13.89" length="39.96" width="3.00" shape="162.06,71.49 195.21,49.18"/>
        <lane id="1490001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.96" shape="163.79,74.07 196.94,51.75"/>
        <lane id="1490001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.96" shape="165.57,76.72 198.73,54.41"/>
    </edge>
    <edge id="1490001#2" from="1490004" to="1490005" name="Via heldout 04 2" priority="11" type="highway.secondary">
        <lane id="1490001#2_0" index="0" allow="pedestrian" speed="13.89" length="95.88" width="3.00" shape="198.53,46.95 278.09,-6.56"/>
        <lane id="1490001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="95.88" shape="200.26,49.52 279.82,-3.98"/>
        <lane id="1490001#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="95.88" shape="202.05,52.18 281.61,-1.33"/>
    </edge>

    <tlLogic id="cluster_1490000_1490003" type="static" programID="0" offset="0">
        <phase duration="37" state="GGgrrrGGGrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrr"/>
        <phase duration="31" state="rrrgGGrrrGrr"/>
        <phase duration="5"  state="rrrgGGrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="1490001" type="dead_end" x="0.00" y="93.17" incLanes="-1490000#0_0 -1490000#0_1 -1490000#0_2" intLanes="" shape="-0.00,93.17 -0.16,102.57 -0.00,93.17"/>
    <junction id="1490002" type="dead_end" x="280.82" y="97.98" incLanes="1490000#1_0 1490000#1_1 1490000#1_2" intLanes="" shape="280.82,97.98 280.98,88.58 280.82,97.98"/>
    <junction id="1490004" type="priority" x="201.28" y="54.62" incLanes="-1490001#2_0 -1490001#2_1 -1490001#2_2 1490001#1_0 1490001#1_1 1490001#1_2 :1490004_w1_0 :1490004_w0_0" intLanes=":1490004_0_0 :1490004_0_1 :1490004_2_0 :1490004_2_1 :1490004_c0_0 :1490004_c1_0" shape="208.19,61.30 197.69,45.70 194.37,47.94 204.87,63.54">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1490005" type="dead_end" x="282.50" y="0.00" incLanes="1490001#2_0 1490001#2_1 1490001#2_2" intLanes="" shape="282.50,0.00 277.25,-7.80 282.50,0.00"/>
    <junction id="cluster_1490000_1490003" type="traffic_light" x="146.23" y="91.66" incLanes="-1490000#1_0 -1490000#1_1 -1490000#1_2 -1490001#1_0 -1490001#1_1 -1490001#1_2 1490000#0_0 1490000#0_1 1490000#0_2 :cluster_1490000_1490003_w1_0 :cluster_1490000_1490003_w2_0 :cluster_1490000_1490003_w0_0" intLanes=":cluster_1490000_1490003_0_0 :cluster_1490000_1490003_0_1 :cluster_1490000_1490003_9_0 :cluster_1490000_1490003_10_0 :cluster_1490000_1490003_4_0 :cluster_1490000_1490003_4_1 :cluster_1490000_1490003_11_0 :cluster_1490000_1490003_7_0 :cluster_1490000_1490003_7_1 :cluster_1490000_1490003_c0_0 :cluster_1490000_1490003_c1_0 :cluster_1490000_1490003_c2_0" shape="171.65,105.51 171.97,86.71 171.27,86.60 171.16,86.48 171.19,86.32 171.38,86.10 171.71,85.85 161.22,70.25 156.12,74.32 152.54,78.10 149.62,81.37 146.49,83.94 142.29,85.58 136.13,86.10 135.81,104.89">
        <request index="0"  response="101000000000" foes="101000110000" cont="0"/>
        <request index="1"  response="101000000000" foes="101000110000" cont="0"/>
        <request index="2"  response="011110000000" foes="011110110000" cont="1"/>
        <request index="3"  response="011110000000" foes="011110000000" cont="1"/>
        <request index="4"  response="110110000111" foes="110110000111" cont="0"/>
        <request index="5"  response="110110000111" foes="110110000111" cont="0"/>
        <request index="6"  response="110000000000" foes="110000000000" cont="1"/>
        <request index="7"  response="101000001000" foes="101000111100" cont="0"/>
        <request index="8"  response="101000000000" foes="101000111100" cont="0"/>
        <request index="9"  response="000000000000" foes="000110001111" cont="0"/>
        <request index="10" response="000000000000" foes="000001111100" cont="0"/>
        <request index="11" response="000000000000" foes="000111110011" cont="0"/>
    </junction>

    <junction id=":cluster_1490000_1490003_9_0" type="internal" x="169.35" y="96.93" incLanes=":cluster_1490000_1490003_2_0 1490000#0_1 1490000#0_2" intLanes=":cluster_1490000_1490003_4_0 :cluster_1490000_1490003_4_1 :cluster_1490000_1490003_7_0 :cluster_1490000_1490003_7_1 :cluster_1490000_1490003_c0_0 :cluster_1490000_1490003_c1_0"/>
    <junction id=":cluster_1490000_1490003_10_0" type="internal" x="167.90" y="90.87" incLanes=":cluster_1490000_1490003_3_0" intLanes=":cluster_1490000_1490003_7_0 :cluster_1490000_1490003_7_1 :cluster_1490000_1490003_c0_0 :cluster_1490000_1490003_c1_0"/>
    <junction id=":cluster_1490000_1490003_11_0" type="internal" x="160.69" y="76.62" incLanes=":cluster_1490000_1490003_6_0" intLanes=":cluster_1490000_1490003_c1_0 :cluster_1490000_1490003_c2_0"/>

    <connection from="-1490000#1" to="-1490000#0" fromLane="1" toLane="1" via=":cluster_1490000_1490003_0_0" tl="cluster_1490000_1490003" linkIndex="0" dir="s" state="o"/>
    <connection from="-1490000#1" to="-1490000#0" fromLane="2" toLane="2" via=":cluster_1490000_1490003_0_1" tl="cluster_1490000_1490003" linkIndex="1" dir="s" state="o"/>
    <connection from="-1490000#1" to="1490001#1" fromLane="2" toLane="2" via=":cluster_1490000_1490003_2_0" tl="cluster_1490000_1490003" linkIndex="2" dir="l" state="o"/>
    <connection from="-1490001#1" to="1490000#1" fromLane="1" toLane="1" via=":cluster_1490000_1490003_3_0" tl="cluster_1490000_1490003" linkIndex="3" dir="r" state="o"/>
    <connection from="-1490001#1" to="-1490000#0" fromLane="1" toLane="1" via=":cluster_1490000_1490003_4_0" tl="cluster_1490000_1490003" linkIndex="4" dir="s" state="o"/>
    <connection from="-1490001#1" to="-1490000#0" fromLane="2" toLane="2" via=":cluster_1490000_1490003_4_1" tl="cluster_1490000_1490003" linkIndex="5" dir="s" state="o"/>
    <connection from="-1490001#2" to="-1490001#1" fromLane="1" toLane="1" via=":1490004_0_0" dir="s" state="M"/>
    <connection from="-1490001#2" to="-1490001#1" fromLane="2" toLane="2" via=":1490004_0_1" dir="s" state="M"/>
    <connection from="1490000#0" to="1490001#1" fromLane="1" toLane="1" via=":cluster_1490000_1490003_6_0" tl="cluster_1490000_1490003" linkIndex="6" dir="R" state="o"/>
    <connection from="1490000#0" to="1490000#1" fromLane="1" toLane="1" via=":cluster_1490000_1490003_7_0" tl="cluster_1490000_1490003" linkIndex="7" dir="s" state="o"/>
    <connection from="1490000#0" to="1490000#1" fromLane="2" toLane="2" via=":cluster_1490000_1490003_7_1" tl="cluster_1490000_1490003" linkIndex="8" dir="s" state="o"/>
    <connection from="1490001#1" to="1490001#2" fromLane="1" toLane="1" via=":1490004_2_0" dir="s" state="M"/>
    <connection from="1490001#1" to="1490001#2" fromLane="2" toLane="2" via=":1490004_2_1" dir="s" state="M"/>

    <connection from=":1490004_0" to="-1490001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1490004_0" to="-1490001#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1490004_2" to="1490001#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1490004_2" to="1490001#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1490000_1490003_0" to="-1490000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1490000_1490003_0" to="-1490000#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1490000_1490003_2" to="1490001#1" fromLane="0" toLane="2" via=":cluster_1490000_1490003_9_0" dir="l" state="m"/>
    <connection from=":cluster_1490000_1490003_9" to="1490001#1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":cluster_1490000_1490003_3" to="1490000#1" fromLane="0" toLane="1" via=":cluster_1490000_1490003_10_0" dir="r" state="m"/>
    <connection from=":cluster_1490000_1490003_10" to="1490000#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1490000_1490003_4" to="-1490000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1490000_1490003_4" to="-1490000#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1490000_1490003_6" to="1490001#1" fromLane="0" toLane="1" via=":cluster_1490000_1490003_11_0" dir="R" state="m"/>
    <connection from=":cluster_1490000_1490003_11" to="1490001#1" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":cluster_1490000_1490003_7" to="1490000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1490000_1490003_7" to="1490000#1" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":1490001_w0" to="1490000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1490000#0" to=":1490001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1490002_w0" to="-1490000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1490000#1" to=":1490002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1490004_c0" to=":1490004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1490004_c1" to=":1490004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1490004_w0" to=":1490004_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1490004_w0" to="-1490001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1490001#2" to=":1490004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1490004_w1" to=":1490004_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1490004_w1" to="1490001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1490001#1" to=":1490004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1490005_w0" to="-1490001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1490001#2" to=":1490005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1490000_1490003_c0" to=":cluster_1490000_1490003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1490000_1490003_c1" to=":cluster_1490000_1490003_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1490000_1490003_c2" to=":cluster_1490000_1490003_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1490000_1490003_w0" to=":cluster_1490000_1490003_c2" fromLane="0" toLane="0" tl="cluster_1490000_1490003" linkIndex="11" dir="s" state="M"/>
    <connection from=":cluster_1490000_1490003_w0" to="-1490000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1490000#1" to=":cluster_1490000_1490003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1490000_1490003_w1" to=":cluster_1490000_1490003_c0" fromLane="0" toLane="0" tl="cluster_1490000_1490003" linkIndex="9" dir="s" state="M"/>
    <connection from=":cluster_1490000_1490003_w1" to="1490000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1490001#1" to=":cluster_1490000_1490003_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1490000_1490003_w2" to=":cluster_1490000_1490003_c1" fromLane="0" toLane="0" tl="cluster_1490000_1490003" linkIndex="10" dir="s" state="M"/>
    <connection from=":cluster_1490000_1490003_w2" to="1490001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1490000#0" to=":cluster_1490000_1490003_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
