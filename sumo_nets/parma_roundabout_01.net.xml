<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_roundabout_01, osm/parma.osm cropped to bbox 10.2994250,44.7993120,10.3032290,44.8020120, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-602836.27,-4961489.30" convBoundary="0.00,0.00,223.72,279.88" origBoundary="10.300302,44.799402,10.303103,44.801922" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="2.00"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1250000_0" function="internal">
        <lane id=":1250000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.39" length="6.26" shape="95.07,143.02 93.49,143.37 92.72,144.35 92.11,145.73 90.99,147.26"/>
    </edge>
    <edge id=":1250000_1" function="internal">
        <lane id=":1250000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.16" length="5.88" shape="91.18,135.45 95.12,139.82"/>
    </edge>
    <edge id=":1250000_2" function="internal">
        <lane id=":1250000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.80" length="13.47" shape="91.18,135.45 93.35,138.44 94.05,141.40 93.26,144.34 90.99,147.26"/>
    </edge>
    <edge id=":1250000_c0" function="crossing" crossingEdges="1250001#0 -1250001#0">
        <lane id=":1250000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="93.15,138.19 93.04,144.59" outlineShape="95.15,138.22 95.04,144.62 95.04,144.72 95.04,144.62 94.11,144.77 93.60,145.21 93.32,145.87 93.10,146.68 92.86,147.29 91.04,144.55 91.15,138.15"/>
    </edge>
    <edge id=":1250000_w0" function="walkingarea">
        <lane id=":1250000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="95.01,146.62 95.04,144.62 94.11,144.77 93.60,145.21 93.32,145.87 93.10,146.68 92.75,147.55"/>
    </edge>
    <edge id=":1250000_w1" function="walkingarea">
        <lane id=":1250000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="91.15,138.15 95.15,138.22 95.18,136.22"/>
    </edge>
    <edge id=":1250004_0" function="internal">
        <lane id=":1250004_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.15" length="5.89" shape="84.37,150.92 78.61,152.16"/>
    </edge>
    <edge id=":1250004_1" function="internal">
        <lane id=":1250004_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.81" length="13.47" shape="84.37,150.92 80.69,151.30 77.78,150.42 75.63,148.27 74.23,144.86"/>
    </edge>
    <edge id=":1250004_2" function="internal">
        <lane id=":1250004_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.16" length="5.94" shape="75.86,150.51 75.86,149.40 75.33,147.72 74.66,146.03 74.23,144.86"/>
    </edge>
    <edge id=":1250004_c0" function="crossing" crossingEdges="1250002#0 -1250002#0">
        <lane id=":1250004_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="81.01,151.27 75.52,147.97" outlineShape="79.98,152.98 74.49,149.68 74.41,149.63 74.49,149.68 74.55,149.13 74.30,148.37 73.87,147.51 73.37,146.64 73.12,146.19 76.55,146.26 82.04,149.55"/>
    </edge>
    <edge id=":1250004_w0" function="walkingarea">
        <lane id=":1250004_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="72.78,148.65 74.49,149.68 74.55,149.13 74.30,148.37 73.87,147.51 73.37,146.64 72.93,145.85"/>
    </edge>
    <edge id=":1250004_w1" function="walkingarea">
        <lane id=":1250004_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="82.04,149.55 79.98,152.98 81.69,154.01"/>
    </edge>
    <edge id=":1250008_0" function="internal">
        <lane id=":1250008_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.39" length="6.27" shape="78.96,130.17 80.06,131.36 81.30,131.53 82.79,131.38 84.68,131.58"/>
    </edge>
    <edge id=":1250008_1" function="internal">
        <lane id=":1250008_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.14" length="5.88" shape="74.35,137.32 76.17,131.72"/>
    </edge>
    <edge id=":1250008_2" function="internal">
        <lane id=":1250008_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.81" length="13.48" shape="74.35,137.32 75.85,133.95 78.08,131.86 81.02,131.08 84.68,131.58"/>
    </edge>
    <edge id=":1250008_c0" function="crossing" crossingEdges="1250003#0 -1250003#0">
        <lane id=":1250008_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="75.74,134.25 81.33,131.14" outlineShape="74.77,132.50 80.36,129.39 80.45,129.34 80.36,129.39 80.96,130.12 81.60,130.34 82.31,130.25 83.12,130.04 83.77,129.95 82.31,132.89 76.71,136.00"/>
    </edge>
    <edge id=":1250008_w0" function="walkingarea">
        <lane id=":1250008_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="82.11,128.42 80.36,129.39 80.96,130.12 81.60,130.34 82.31,130.25 83.12,130.04 84.05,129.91"/>
    </edge>
    <edge id=":1250008_w1" function="walkingarea">
        <lane id=":1250008_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="76.71,136.00 74.77,132.50 73.02,133.47"/>
    </edge>
    <edge id=":1250013_0" function="internal">
        <lane id=":1250013_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="109.35,143.24 105.36,143.18"/>
    </edge>
    <edge id=":1250013_1" function="internal">
        <lane id=":1250013_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="105.40,139.98 109.41,140.04"/>
    </edge>
    <edge id=":1250013_c0" function="crossing" crossingEdges="1250001#1 -1250001#1">
        <lane id=":1250013_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="107.43,138.41 107.33,144.81" outlineShape="109.43,138.44 109.33,144.84 105.30,146.78 109.30,146.84 109.33,144.84 105.33,144.78 109.33,144.84 105.33,144.78 105.43,138.38 109.43,138.34 109.46,136.44 105.46,136.38"/>
    </edge>
    <edge id=":1250013_c1" function="crossing" crossingEdges="-1250001#0 1250001#0">
        <lane id=":1250013_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="107.33,144.81 107.43,138.41" outlineShape="105.33,144.78 105.43,138.38 109.46,136.44 105.46,136.38 105.43,138.28 109.43,138.44 109.33,144.84 105.33,144.78 105.30,146.78 109.30,146.84 109.33,144.84"/>
    </edge>
    <edge id=":1250013_w0" function="walkingarea">
        <lane id=":1250013_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="109.33,144.84 105.33,144.78 105.30,146.78 109.30,146.84 109.33,144.84 105.33,144.78"/>
    </edge>
    <edge id=":1250013_w1" function="walkingarea">
        <lane id=":1250013_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="105.43,138.38 109.43,138.44 109.46,136.44 105.46,136.38 105.43,138.38 109.43,138.44"/>
    </edge>
    <edge id=":1250014_0" function="internal">
        <lane id=":1250014_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="144.05,143.80 140.05,143.74"/>
    </edge>
    <edge id=":1250014_1" function="internal">
        <lane id=":1250014_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="140.11,140.54 144.11,140.60"/>
    </edge>
    <edge id=":1250014_c0" function="crossing" crossingEdges="1250001#2 -1250001#2">
        <lane id=":1250014_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="142.13,138.97 142.03,145.37" outlineShape="144.13,139.00 144.03,145.40 140.00,147.34 144.00,147.40 144.03,145.50 140.03,145.34 140.13,138.94 140.16,136.94 140.13,138.94"/>
    </edge>
    <edge id=":1250014_c1" function="crossing" crossingEdges="-1250001#1 1250001#1">
        <lane id=":1250014_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="142.03,145.37 142.13,138.97" outlineShape="140.03,145.44 140.13,138.94 144.13,139.00 140.13,138.94 144.13,139.00 144.03,145.40"/>
    </edge>
    <edge id=":1250014_w0" function="walkingarea">
        <lane id=":1250014_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="144.03,145.40 140.03,145.34 140.00,147.34 144.00,147.40 144.03,145.40 140.03,145.34"/>
    </edge>
    <edge id=":1250014_w1" function="walkingarea">
        <lane id=":1250014_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="140.13,138.94 144.13,139.00 144.16,137.00 140.16,136.94 140.13,138.94 144.13,139.00"/>
    </edge>
    <edge id=":1250015_w0" function="walkingarea">
        <lane id=":1250015_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="223.67,146.68 223.64,148.68 223.80,138.28 223.77,140.28"/>
    </edge>
    <edge id=":1250017_0" function="internal">
        <lane id=":1250017_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="73.33,160.93 71.27,164.36"/>
    </edge>
    <edge id=":1250017_1" function="internal">
        <lane id=":1250017_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="68.53,162.71 70.59,159.28"/>
    </edge>
    <edge id=":1250017_c0" function="crossing" crossingEdges="-1250002#0 1250002#0">
        <lane id=":1250017_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="68.19,160.17 73.67,163.47" outlineShape="69.22,158.46 74.70,161.75 74.36,166.21 76.42,162.79 74.70,161.75 72.64,165.18 74.70,161.75 72.64,165.18 67.16,161.89 69.22,158.46 67.50,157.43 65.44,160.86"/>
    </edge>
    <edge id=":1250017_c1" function="crossing" crossingEdges="1250002#1 -1250002#1">
        <lane id=":1250017_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="73.67,163.47 68.19,160.17" outlineShape="72.64,165.18 67.16,161.89 69.22,158.46 67.50,157.43 65.44,160.86 67.07,161.83 69.22,158.46 74.70,161.75 72.64,165.18 74.36,166.21 76.42,162.79 74.70,161.75"/>
    </edge>
    <edge id=":1250017_w0" function="walkingarea">
        <lane id=":1250017_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="74.70,161.75 72.64,165.18 74.36,166.21 76.42,162.79 74.70,161.75 72.64,165.18"/>
    </edge>
    <edge id=":1250017_w1" function="walkingarea">
        <lane id=":1250017_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="67.16,161.89 69.22,158.46 67.50,157.43 65.44,160.86 67.16,161.89 69.22,158.46"/>
    </edge>
    <edge id=":1250018_w0" function="walkingarea">
        <lane id=":1250018_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="-2.74,278.23 -4.46,277.20 4.46,282.56 2.74,281.53"/>
    </edge>
    <edge id=":1250020_0" function="internal">
        <lane id=":1250020_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="71.18,122.79 69.23,119.29"/>
    </edge>
    <edge id=":1250020_1" function="internal">
        <lane id=":1250020_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="72.02,117.73 73.97,121.22"/>
    </edge>
    <edge id=":1250020_c0" function="crossing" crossingEdges="-1250003#0 1250003#0">
        <lane id=":1250020_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="74.39,118.70 68.81,121.82" outlineShape="75.37,120.44 69.78,123.57 66.09,121.05 68.04,124.54 69.70,123.62 67.83,120.08 73.42,116.95 75.16,115.98 73.42,116.95"/>
    </edge>
    <edge id=":1250020_c1" function="crossing" crossingEdges="1250003#1 -1250003#1">
        <lane id=":1250020_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="68.81,121.82 74.39,118.70" outlineShape="67.83,120.07 73.42,116.95 75.37,120.45 73.42,116.95 75.37,120.45 69.78,123.57 67.83,120.07 67.74,120.12"/>
    </edge>
    <edge id=":1250020_w0" function="walkingarea">
        <lane id=":1250020_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="69.78,123.57 67.83,120.07 66.08,121.05 68.04,124.54 69.78,123.57 67.83,120.08"/>
    </edge>
    <edge id=":1250020_w1" function="walkingarea">
        <lane id=":1250020_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="73.42,116.95 75.37,120.44 77.11,119.47 75.17,115.98 73.42,116.95 75.37,120.45"/>
    </edge>
    <edge id=":1250021_0" function="internal">
        <lane id=":1250021_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="41.60,69.79 39.65,66.29"/>
    </edge>
    <edge id=":1250021_1" function="internal">
        <lane id=":1250021_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="4.00" shape="42.44,64.73 44.39,68.23"/>
    </edge>
    <edge id=":1250021_c0" function="crossing" crossingEdges="-1250003#1 1250003#1">
        <lane id=":1250021_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="44.81,65.70 39.23,68.82" outlineShape="45.79,67.45 40.20,70.57 38.25,67.07 40.20,70.57 38.25,67.07 43.84,63.95 45.88,67.40 47.54,66.47 45.59,62.98 43.84,63.95"/>
    </edge>
    <edge id=":1250021_c1" function="crossing" crossingEdges="1250003#2 -1250003#2">
        <lane id=":1250021_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="39.23,68.82 44.81,65.70" outlineShape="38.25,67.07 43.84,63.95 47.54,66.47 45.59,62.98 43.93,63.91 45.79,67.45 40.20,70.57 38.45,71.54 40.20,70.57"/>
    </edge>
    <edge id=":1250021_w0" function="walkingarea">
        <lane id=":1250021_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="40.20,70.57 38.25,67.07 36.50,68.05 38.45,71.54 40.20,70.57 38.25,67.07"/>
    </edge>
    <edge id=":1250021_w1" function="walkingarea">
        <lane id=":1250021_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="43.84,63.95 45.79,67.45 47.54,66.47 45.59,62.98 43.84,63.95 45.79,67.45"/>
    </edge>
    <edge id=":1250022_w0" function="walkingarea">
        <lane id=":1250022_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="7.27,-1.56 9.02,-2.53 -0.06,2.53 1.69,1.56"/>
    </edge>

    <edge id="-1250001#0" from="1250013" to="1250000" name="Via roundabout 01 2" priority="3" type="highway.residential" shape="107.38,141.61 99.35,141.49 93.33,141.39">
        <lane id="-1250001#0_0" index="0" allow="pedestrian" speed="8.33" length="10.29" width="2.00" shape="105.32,145.78 99.28,145.69 95.03,145.62"/>
        <lane id="-1250001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.29" shape="105.36,143.18 99.32,143.09 95.07,143.02"/>
    </edge>
    <edge id="-1250001#1" from="1250014" to="1250013" name="Via roundabout 01 2" priority="3" type="highway.residential">
        <lane id="-1250001#1_0" index="0" allow="pedestrian" speed="8.33" length="30.70" width="2.00" shape="140.01,146.34 109.31,145.84"/>
        <lane id="-1250001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="30.70" shape="140.05,143.74 109.35,143.24"/>
    </edge>
    <edge id="-1250001#2" from="1250015" to="1250014" name="Via roundabout 01 2" priority="3" type="highway.residential">
        <lane id="-1250001#2_0" index="0" allow="pedestrian" speed="8.33" length="79.65" width="2.00" shape="223.65,147.68 144.01,146.40"/>
        <lane id="-1250001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.65" shape="223.69,145.08 144.05,143.80"/>
    </edge>
    <edge id="-1250002#0" from="1250017" to="1250004" name="Via roundabout 01 3" priority="3" type="highway.residential" shape="70.93,161.82 75.06,154.95 78.15,149.81">
        <lane id="-1250002#0_0" index="0" allow="pedestrian" speed="8.33" length="10.24" width="2.00" shape="68.36,157.94 71.46,152.79 73.63,149.17"/>
        <lane id="-1250002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.24" shape="70.59,159.28 73.69,154.13 75.86,150.51"/>
    </edge>
    <edge id="-1250002#1" from="1250018" to="1250017" name="Via roundabout 01 3" priority="3" type="highway.residential">
        <lane id="-1250002#1_0" index="0" allow="pedestrian" speed="8.33" length="135.73" width="2.00" shape="-3.60,277.72 66.30,161.37"/>
        <lane id="-1250002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="135.73" shape="-1.37,279.06 68.53,162.71"/>
    </edge>
    <edge id="-1250003#0" from="1250020" to="1250008" name="Via roundabout 01 4" priority="3" type="highway.residential" shape="71.60,120.26 75.51,127.25 78.43,132.50">
        <lane id="-1250003#0_0" index="0" allow="pedestrian" speed="8.33" length="10.24" width="2.00" shape="76.24,119.96 79.18,125.20 81.24,128.90"/>
        <lane id="-1250003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.24" shape="73.97,121.22 76.91,126.47 78.96,130.17"/>
    </edge>
    <edge id="-1250003#1" from="1250021" to="1250020" name="Via roundabout 01 4" priority="3" type="highway.residential">
        <lane id="-1250003#1_0" index="0" allow="pedestrian" speed="8.33" length="56.70" width="2.00" shape="46.66,66.96 74.29,116.47"/>
        <lane id="-1250003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="56.70" shape="44.39,68.23 72.02,117.73"/>
    </edge>
    <edge id="-1250003#2" from="1250022" to="1250021" name="Via roundabout 01 4" priority="3" type="highway.residential">
        <lane id="-1250003#2_0" index="0" allow="pedestrian" speed="8.33" length="75.03" width="2.00" shape="8.15,-2.05 44.71,63.47"/>
        <lane id="-1250003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="75.03" shape="5.88,-0.78 42.44,64.73"/>
    </edge>
    <edge id="1250000#0" from="1250000" to="1250004" name="Rotatoria Via roundabout 01 1" priority="10" type="highway.tertiary" spreadType="center" shape="93.33,141.39 91.91,146.37 88.18,149.97 83.14,151.23 78.15,149.81">
        <lane id="1250000#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="7.84" shape="90.99,147.26 88.18,149.97 84.37,150.92"/>
    </edge>
    <edge id="1250000#1" from="1250004" to="1250008" name="Rotatoria Via roundabout 01 1" priority="10" type="highway.tertiary" spreadType="center" shape="78.15,149.81 74.54,146.09 73.28,141.07 74.70,136.09 78.43,132.50">
        <lane id="1250000#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="7.80" shape="74.23,144.86 73.28,141.07 74.35,137.32"/>
    </edge>
    <edge id="1250000#2" from="1250008" to="1250000" name="Rotatoria Via roundabout 01 1" priority="10" type="highway.tertiary" spreadType="center" shape="78.43,132.50 83.46,131.23 88.46,132.66 92.07,136.37 93.33,141.39">
        <lane id="1250000#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="7.83" shape="84.68,131.58 88.46,132.66 91.18,135.45"/>
    </edge>
    <edge id="1250001#0" from="1250000" to="1250013" name="Via roundabout 01 2" priority="3" type="highway.residential" shape="93.33,141.39 99.35,141.49 107.38,141.61">
        <lane id="1250001#0_0" index="0" allow="pedestrian" speed="8.33" length="10.28" width="2.00" shape="95.17,137.22 99.42,137.29 105.44,137.38"/>
        <lane id="1250001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.28" shape="95.12,139.82 99.38,139.89 105.40,139.98"/>
    </edge>
    <edge id="1250001#1" from="1250013" to="1250014" name="Via roundabout 01 2" priority="3" type="highway.residential">
        <lane id="1250001#1_0" index="0" allow="pedestrian" speed="8.33" length="30.70" width="2.00" shape="109.45,137.44 140.15,137.94"/>
        <lane id="1250001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="30.70" shape="109.41,140.04 140.11,140.54"/>
    </edge>
    <edge id="1250001#2" from="1250014" to="1250015" name="Via roundabout 01 2" priority="3" type="highway.residential">
        <lane id="1250001#2_0" index="0" allow="pedestrian" speed="8.33" length="79.65" width="2.00" shape="144.15,138.00 223.79,139.28"/>
        <lane id="1250001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="79.65" shape="144.11,140.60 223.75,141.88"/>
    </edge>
    <edge id="1250002#0" from="1250004" to="1250017" name="Via roundabout 01 3" priority="3" type="highway.residential" shape="78.15,149.81 75.06,154.95 70.93,161.82">
        <lane id="1250002#0_0" index="0" allow="pedestrian" speed="8.33" length="10.24" width="2.00" shape="80.83,153.50 78.66,157.11 75.56,162.27"/>
        <lane id="1250002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.24" shape="78.61,152.16 76.43,155.77 73.33,160.93"/>
    </edge>
    <edge id="1250002#1" from="1250017" to="1250018" name="Via roundabout 01 3" priority="3" type="highway.residential">
        <lane id="1250002#1_0" index="0" allow="pedestrian" speed="8.33" length="135.73" width="2.00" shape="73.50,165.70 3.60,282.04"/>
        <lane id="1250002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="135.73" shape="71.27,164.36 1.37,280.70"/>
    </edge>
    <edge id="1250003#0" from="1250008" to="1250020" name="Via roundabout 01 4" priority="3" type="highway.residential" shape="78.43,132.50 75.51,127.25 71.60,120.26">
        <lane id="1250003#0_0" index="0" allow="pedestrian" speed="8.33" length="10.23" width="2.00" shape="73.89,132.99 71.84,129.30 68.91,124.06"/>
        <lane id="1250003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.23" shape="76.17,131.72 74.11,128.03 71.18,122.79"/>
    </edge>
    <edge id="1250003#1" from="1250020" to="1250021" name="Via roundabout 01 4" priority="3" type="highway.residential">
        <lane id="1250003#1_0" index="0" allow="pedestrian" speed="8.33" length="56.70" width="2.00" shape="66.96,120.56 39.33,71.05"/>
        <lane id="1250003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="56.70" shape="69.23,119.29 41.60,69.79"/>
    </edge>
    <edge id="1250003#2" from="1250021" to="1250022" name="Via roundabout 01 4" priority="3" type="highway.residential">
        <lane id="1250003#2_0" index="0" allow="pedestrian" speed="8.33" length="75.03" width="2.00" shape="37.38,67.56 0.81,2.05"/>
        <lane id="1250003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="75.03" shape="39.65,66.29 3.08,0.78"/>
    </edge>

    <junction id="1250000" type="priority" x="93.33" y="141.39" incLanes="-1250001#0_0 -1250001#0_1 1250000#2_0 :1250000_w1_0" intLanes=":1250000_0_0 :1250000_1_0 :1250000_2_0 :1250000_c0_0" shape="95.01,146.62 95.18,136.22 94.22,136.09 93.91,135.93 93.62,135.69 93.32,135.37 92.93,134.95 89.43,135.95 90.90,137.77 91.77,139.57 92.04,141.37 91.72,143.16 90.79,144.93 89.26,146.70 92.72,147.81">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1250004" type="priority" x="78.15" y="149.81" incLanes="1250000#0_0 -1250002#0_0 -1250002#0_1 :1250004_w1_0" intLanes=":1250004_0_0 :1250004_1_0 :1250004_2_0 :1250004_c0_0" shape="83.93,152.68 84.81,149.16 82.50,149.52 80.50,149.37 78.81,148.70 77.42,147.53 76.34,145.84 75.57,143.63 72.89,146.08 73.06,147.12 73.07,147.57 73.03,147.97 72.93,148.34 72.78,148.65 81.69,154.01 82.29,153.24 82.59,153.05 82.94,152.92 83.37,152.81">
        <request index="0" response="1000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="1010" foes="1010" cont="0"/>
        <request index="3" response="0000" foes="0101" cont="0"/>
    </junction>
    <junction id="1250008" type="priority" x="78.43" y="132.50" incLanes="-1250003#0_0 -1250003#0_1 1250000#1_0 :1250008_w1_0" intLanes=":1250008_0_0 :1250008_1_0 :1250008_2_0 :1250008_c0_0" shape="85.07,133.35 84.29,129.80 82.11,128.42 73.02,133.47 73.38,134.37 73.40,134.72 73.34,135.08 73.21,135.51 73.05,136.05 75.65,138.59 76.49,136.41 77.63,134.75 79.05,133.61 80.76,133.00 82.77,132.92">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1250013" type="priority" x="107.38" y="141.61" incLanes="-1250001#1_0 -1250001#1_1 1250001#0_0 1250001#0_1 :1250013_w1_0 :1250013_w0_0" intLanes=":1250013_0_0 :1250013_1_0 :1250013_c0_0 :1250013_c1_0" shape="109.30,146.84 109.46,136.44 105.46,136.38 105.30,146.78">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1250014" type="priority" x="142.08" y="142.17" incLanes="-1250001#2_0 -1250001#2_1 1250001#1_0 1250001#1_1 :1250014_w1_0 :1250014_w0_0" intLanes=":1250014_0_0 :1250014_1_0 :1250014_c0_0 :1250014_c1_0" shape="144.00,147.40 144.16,137.00 140.16,136.94 140.00,147.34">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1250015" type="dead_end" x="223.72" y="143.48" incLanes="1250001#2_0 1250001#2_1" intLanes="" shape="223.72,143.48 223.80,138.28 223.72,143.48"/>
    <junction id="1250017" type="priority" x="70.93" y="161.82" incLanes="1250002#0_0 1250002#0_1 -1250002#1_0 -1250002#1_1 :1250017_w1_0 :1250017_w0_0" intLanes=":1250017_0_0 :1250017_1_0 :1250017_c0_0 :1250017_c1_0" shape="76.42,162.79 67.50,157.43 65.44,160.86 74.36,166.21">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1250018" type="dead_end" x="0.00" y="279.88" incLanes="1250002#1_0 1250002#1_1" intLanes="" shape="0.00,279.88 4.46,282.56 0.00,279.88"/>
    <junction id="1250020" type="priority" x="71.60" y="120.26" incLanes="1250003#0_0 1250003#0_1 -1250003#1_0 -1250003#1_1 :1250020_w1_0 :1250020_w0_0" intLanes=":1250020_0_0 :1250020_1_0 :1250020_c0_0 :1250020_c1_0" shape="68.04,124.54 77.11,119.47 75.17,115.98 66.08,121.05">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1250021" type="priority" x="42.02" y="67.26" incLanes="1250003#1_0 1250003#1_1 -1250003#2_0 -1250003#2_1 :1250021_w1_0 :1250021_w0_0" intLanes=":1250021_0_0 :1250021_1_0 :1250021_c0_0 :1250021_c1_0" shape="38.45,71.54 47.54,66.47 45.59,62.98 36.50,68.05">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1250022" type="dead_end" x="4.48" y="0.00" incLanes="1250003#2_0 1250003#2_1" intLanes="" shape="4.48,0.00 -0.06,2.53 4.48,0.00"/>

    <connection from="-1250001#0" to="1250000#0" fromLane="1" toLane="0" via=":1250000_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1250001#1" to="-1250001#0" fromLane="1" toLane="1" via=":1250013_0_0" dir="s" state="M"/>
    <connection from="-1250001#2" to="-1250001#1" fromLane="1" toLane="1" via=":1250014_0_0" dir="s" state="M"/>
    <connection from="-1250002#0" to="1250000#1" fromLane="1" toLane="0" via=":1250004_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1250002#1" to="-1250002#0" fromLane="1" toLane="1" via=":1250017_1_0" dir="s" state="M"/>
    <connection from="-1250003#0" to="1250000#2" fromLane="1" toLane="0" via=":1250008_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1250003#1" to="-1250003#0" fromLane="1" toLane="1" via=":1250020_1_0" dir="s" state="M"/>
    <connection from="-1250003#2" to="-1250003#1" fromLane="1" toLane="1" via=":1250021_1_0" dir="s" state="M"/>
    <connection from="1250000#0" to="1250002#0" fromLane="0" toLane="1" via=":1250004_0_0" dir="r" state="m"/>
    <connection from="1250000#0" to="1250000#1" fromLane="0" toLane="0" via=":1250004_1_0" dir="s" state="M"/>
    <connection from="1250000#1" to="1250003#0" fromLane="0" toLane="1" via=":1250008_1_0" dir="r" state="m"/>
    <connection from="1250000#1" to="1250000#2" fromLane="0" toLane="0" via=":1250008_2_0" dir="s" state="M"/>
    <connection from="1250000#2" to="1250001#0" fromLane="0" toLane="1" via=":1250000_1_0" dir="r" state="m"/>
    <connection from="1250000#2" to="1250000#0" fromLane="0" toLane="0" via=":1250000_2_0" dir="s" state="M"/>
    <connection from="1250001#0" to="1250001#1" fromLane="1" toLane="1" via=":1250013_1_0" dir="s" state="M"/>
    <connection from="1250001#1" to="1250001#2" fromLane="1" toLane="1" via=":1250014_1_0" dir="s" state="M"/>
    <connection from="1250002#0" to="1250002#1" fromLane="1" toLane="1" via=":1250017_0_0" dir="s" state="M"/>
    <connection from="1250003#0" to="1250003#1" fromLane="1" toLane="1" via=":1250020_0_0" dir="s" state="M"/>
    <connection from="1250003#1" to="1250003#2" fromLane="1" toLane="1" via=":1250021_0_0" dir="s" state="M"/>

    <connection from=":1250000_0" to="1250000#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1250000_1" to="1250001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1250000_2" to="1250000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250004_0" to="1250002#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1250004_1" to="1250000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250004_2" to="1250000#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1250008_0" to="1250000#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1250008_1" to="1250003#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1250008_2" to="1250000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250013_0" to="-1250001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1250013_1" to="1250001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1250014_0" to="-1250001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1250014_1" to="1250001#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1250017_0" to="1250002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1250017_1" to="-1250002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1250020_0" to="1250003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1250020_1" to="-1250003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1250021_0" to="1250003#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1250021_1" to="-1250003#1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1250000_c0" to=":1250000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1250001#0" to=":1250000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250000_w1" to=":1250000_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250000_w1" to="1250001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250004_c0" to=":1250004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1250002#0" to=":1250004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250004_w1" to=":1250004_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250004_w1" to="1250002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250008_c0" to=":1250008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1250003#0" to=":1250008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250008_w1" to=":1250008_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250008_w1" to="1250003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250013_c0" to=":1250013_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250013_c1" to=":1250013_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250013_w0" to=":1250013_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1250013_w0" to="-1250001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1250001#1" to=":1250013_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250013_w1" to=":1250013_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1250013_w1" to="1250001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1250001#0" to=":1250013_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250014_c0" to=":1250014_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250014_c1" to=":1250014_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250014_w0" to=":1250014_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1250014_w0" to="-1250001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1250001#2" to=":1250014_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250014_w1" to=":1250014_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1250014_w1" to="1250001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1250001#1" to=":1250014_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250015_w0" to="-1250001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1250001#2" to=":1250015_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250017_c0" to=":1250017_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250017_c1" to=":1250017_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250017_w0" to=":1250017_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1250017_w0" to="1250002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1250002#0" to=":1250017_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250017_w1" to=":1250017_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1250017_w1" to="-1250002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1250002#1" to=":1250017_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250018_w0" to="-1250002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1250002#1" to=":1250018_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250020_c0" to=":1250020_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250020_c1" to=":1250020_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250020_w0" to=":1250020_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1250020_w0" to="1250003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1250003#0" to=":1250020_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250020_w1" to=":1250020_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1250020_w1" to="-1250003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1250003#1" to=":1250020_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250021_c0" to=":1250021_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250021_c1" to=":1250021_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250021_w0" to=":1250021_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1250021_w0" to="1250003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1250003#1" to=":1250021_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250021_w1" to=":1250021_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1250021_w1" to="-1250003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1250003#2" to=":1250021_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1250022_w0" to="-1250003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1250003#2" to=":1250022_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="1250000 1250004 1250008" edges="1250000#0 1250000#1 1250000#2"/>

</net>
