<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_crossroad_06, osm/parma.osm cropped to bbox 10.3207340,44.8030920,10.3245380,44.8057910, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604457.61,-4961937.60" convBoundary="0.00,0.00,280.82,279.88" origBoundary="10.320861,44.803182,10.324412,44.805701" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1210002_0" function="internal">
        <lane id=":1210002_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="250.19,146.53 246.19,146.47"/>
        <lane id=":1210002_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="250.24,143.33 246.24,143.27"/>
    </edge>
    <edge id=":1210002_2" function="internal">
        <lane id=":1210002_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="246.35,136.87 250.35,136.93"/>
        <lane id=":1210002_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="246.30,140.07 250.30,140.13"/>
    </edge>
    <edge id=":1210002_c0" function="crossing" crossingEdges="1210000#2 -1210000#2">
        <lane id=":1210002_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="248.37,135.30 248.17,148.10" outlineShape="250.37,135.33 250.17,148.13 246.17,148.07 246.12,151.07 250.12,151.13 250.17,148.13 246.17,148.07 246.37,135.27 250.37,135.33 250.42,132.33 246.42,132.27 246.37,135.27"/>
    </edge>
    <edge id=":1210002_c1" function="crossing" crossingEdges="-1210000#1 1210000#1">
        <lane id=":1210002_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="248.17,148.10 248.37,135.30" outlineShape="246.17,148.07 246.37,135.27 250.37,135.33 246.37,135.27 250.37,135.33 250.17,148.13 246.17,148.07 246.12,151.07 250.12,151.13 250.17,148.13"/>
    </edge>
    <edge id=":1210002_w0" function="walkingarea">
        <lane id=":1210002_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="250.17,148.13 246.17,148.07 246.12,151.07 250.12,151.13 250.17,148.13 246.17,148.07"/>
    </edge>
    <edge id=":1210002_w1" function="walkingarea">
        <lane id=":1210002_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="246.37,135.27 250.37,135.33 250.42,132.33 246.42,132.27 246.37,135.27 250.37,135.33"/>
    </edge>
    <edge id=":1210003_w0" function="walkingarea">
        <lane id=":1210003_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="280.72,148.63 280.67,151.63 280.97,132.83 280.92,135.83"/>
    </edge>
    <edge id=":1210004_0" function="internal">
        <lane id=":1210004_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="61.49,143.46 57.49,143.40"/>
        <lane id=":1210004_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="61.54,140.26 57.54,140.20"/>
    </edge>
    <edge id=":1210004_2" function="internal">
        <lane id=":1210004_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="57.65,133.80 61.65,133.86"/>
        <lane id=":1210004_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="57.60,137.00 61.60,137.06"/>
    </edge>
    <edge id=":1210004_c0" function="crossing" crossingEdges="-1210001#0 1210001#0">
        <lane id=":1210004_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="59.67,132.23 59.47,145.03" outlineShape="61.67,132.26 61.46,145.16 57.47,145.00 57.42,148.00 61.42,148.06 61.47,145.06 57.47,145.00 57.67,132.20 57.71,130.20 57.67,132.20"/>
    </edge>
    <edge id=":1210004_c1" function="crossing" crossingEdges="1210001#1 -1210001#1">
        <lane id=":1210004_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="59.47,145.03 59.67,132.23" outlineShape="57.47,145.00 57.67,132.20 61.67,132.26 57.67,132.20 61.67,132.26 61.47,145.06 57.46,145.10 57.42,148.00 61.42,148.06 61.47,145.06"/>
    </edge>
    <edge id=":1210004_w0" function="walkingarea">
        <lane id=":1210004_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="61.47,145.06 57.47,145.00 57.42,148.00 61.42,148.06 61.47,145.06 57.47,145.00"/>
    </edge>
    <edge id=":1210004_w1" function="walkingarea">
        <lane id=":1210004_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="57.67,132.20 61.67,132.26 61.72,129.26 57.72,129.20 57.67,132.20 61.67,132.26"/>
    </edge>
    <edge id=":1210005_w0" function="walkingarea">
        <lane id=":1210005_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="0.10,131.26 0.15,128.26 -0.15,147.06 -0.10,144.06"/>
    </edge>
    <edge id=":1210006_0" function="internal">
        <lane id=":1210006_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="140.77,215.97 140.71,219.97"/>
    </edge>
    <edge id=":1210006_1" function="internal">
        <lane id=":1210006_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="137.51,219.91 137.57,215.91"/>
    </edge>
    <edge id=":1210006_c0" function="crossing" crossingEdges="-1210002#0 1210002#0">
        <lane id=":1210006_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="135.94,217.89 142.34,217.99" outlineShape="135.97,215.89 142.37,215.99 142.41,219.99 145.31,220.04 145.37,216.04 142.37,215.99 142.31,219.99 142.37,215.99 142.31,219.99 135.91,219.89 135.87,215.89 132.97,215.84 132.91,219.84 135.91,219.89"/>
    </edge>
    <edge id=":1210006_c1" function="crossing" crossingEdges="1210002#1 -1210002#1">
        <lane id=":1210006_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="142.34,217.99 135.94,217.89" outlineShape="142.31,219.99 135.91,219.89 135.97,215.89 132.97,215.84 132.91,219.84 135.81,219.89 135.97,215.89 142.37,215.99 142.31,219.99 145.31,220.04 145.37,216.04 142.37,215.99"/>
    </edge>
    <edge id=":1210006_w0" function="walkingarea">
        <lane id=":1210006_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="142.37,215.99 142.31,219.99 145.31,220.04 145.37,216.04 142.37,215.99 142.31,219.99"/>
    </edge>
    <edge id=":1210006_w1" function="walkingarea">
        <lane id=":1210006_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="135.91,219.89 135.97,215.89 132.97,215.84 132.91,219.84 135.91,219.89 135.97,215.89"/>
    </edge>
    <edge id=":1210007_w0" function="walkingarea">
        <lane id=":1210007_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="134.94,279.83 131.94,279.78 144.34,279.98 141.34,279.93"/>
    </edge>
    <edge id=":1210008_0" function="internal">
        <lane id=":1210008_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="142.58,105.05 142.52,109.05"/>
    </edge>
    <edge id=":1210008_1" function="internal">
        <lane id=":1210008_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="139.32,108.99 139.38,104.99"/>
    </edge>
    <edge id=":1210008_c0" function="crossing" crossingEdges="1210003#1 -1210003#1">
        <lane id=":1210008_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.75,106.97 144.15,107.07" outlineShape="137.78,104.97 144.18,105.07 144.12,109.07 147.12,109.12 147.18,105.12 144.18,105.07 144.12,109.07 137.72,108.97 135.72,108.93 137.72,108.97"/>
    </edge>
    <edge id=":1210008_c1" function="crossing" crossingEdges="-1210003#0 1210003#0">
        <lane id=":1210008_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="144.15,107.07 137.75,106.97" outlineShape="144.12,109.07 137.72,108.97 137.78,104.97 137.72,108.97 137.78,104.97 144.18,105.07"/>
    </edge>
    <edge id=":1210008_w0" function="walkingarea">
        <lane id=":1210008_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="144.18,105.07 144.12,109.07 147.12,109.12 147.18,105.12 144.18,105.07 144.12,109.07"/>
    </edge>
    <edge id=":1210008_w1" function="walkingarea">
        <lane id=":1210008_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="137.72,108.97 137.78,104.97 134.78,104.92 134.72,108.92 137.72,108.97 137.78,104.97"/>
    </edge>
    <edge id=":1210009_w0" function="walkingarea">
        <lane id=":1210009_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="145.89,0.05 148.89,0.10 136.49,-0.10 139.49,-0.05"/>
    </edge>
    <edge id=":cluster_1210000_1210001_0" function="internal">
        <lane id=":cluster_1210000_1210001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.29" length="10.43" shape="154.38,144.97 148.93,145.26 145.02,146.34 144.31,146.91"/>
    </edge>
    <edge id=":cluster_1210000_1210001_1" function="internal">
        <lane id=":cluster_1210000_1210001_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.75" shape="154.38,144.97 132.63,144.61"/>
        <lane id=":cluster_1210000_1210001_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.75" shape="154.43,141.77 132.68,141.42"/>
    </edge>
    <edge id=":cluster_1210000_1210001_3" function="internal">
        <lane id=":cluster_1210000_1210001_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.00" length="6.23" shape="154.43,141.77 148.26,140.96"/>
    </edge>
    <edge id=":cluster_1210000_1210001_14" function="internal">
        <lane id=":cluster_1210000_1210001_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.29" length="4.88" shape="144.31,146.91 142.65,148.21 141.83,150.87"/>
    </edge>
    <edge id=":cluster_1210000_1210001_15" function="internal">
        <lane id=":cluster_1210000_1210001_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.00" length="16.53" shape="148.26,140.96 147.60,140.88 142.75,138.45 139.88,134.50 138.99,129.02"/>
    </edge>
    <edge id=":cluster_1210000_1210001_4" function="internal">
        <lane id=":cluster_1210000_1210001_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.29" length="11.30" shape="142.19,129.07 142.92,131.75 145.23,133.69 149.10,134.90 150.54,135.03"/>
    </edge>
    <edge id=":cluster_1210000_1210001_5" function="internal">
        <lane id=":cluster_1210000_1210001_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.80" shape="142.19,129.07 141.83,150.87"/>
    </edge>
    <edge id=":cluster_1210000_1210001_6" function="internal">
        <lane id=":cluster_1210000_1210001_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.87" length="5.70" shape="142.19,129.07 141.52,134.53 141.43,134.71"/>
    </edge>
    <edge id=":cluster_1210000_1210001_16" function="internal">
        <lane id=":cluster_1210000_1210001_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.29" length="4.01" shape="150.54,135.03 154.54,135.37"/>
    </edge>
    <edge id=":cluster_1210000_1210001_17" function="internal">
        <lane id=":cluster_1210000_1210001_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.87" length="11.96" shape="141.43,134.71 139.71,138.40 136.77,140.70 132.68,141.42"/>
    </edge>
    <edge id=":cluster_1210000_1210001_7" function="internal">
        <lane id=":cluster_1210000_1210001_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="5.59" shape="132.79,135.02 135.46,134.68 137.39,133.57 137.74,133.00"/>
    </edge>
    <edge id=":cluster_1210000_1210001_8" function="internal">
        <lane id=":cluster_1210000_1210001_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.75" shape="132.79,135.02 154.54,135.37"/>
        <lane id=":cluster_1210000_1210001_8_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.75" shape="132.74,138.22 154.49,138.57"/>
    </edge>
    <edge id=":cluster_1210000_1210001_10" function="internal">
        <lane id=":cluster_1210000_1210001_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.86" length="3.80" shape="132.74,138.22 136.46,138.99"/>
    </edge>
    <edge id=":cluster_1210000_1210001_18" function="internal">
        <lane id=":cluster_1210000_1210001_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="4.25" shape="137.74,133.00 138.56,131.68 138.99,129.02"/>
    </edge>
    <edge id=":cluster_1210000_1210001_19" function="internal">
        <lane id=":cluster_1210000_1210001_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.86" length="13.86" shape="136.46,138.99 136.79,139.06 139.66,141.45 141.34,145.39 141.83,150.87"/>
    </edge>
    <edge id=":cluster_1210000_1210001_11" function="internal">
        <lane id=":cluster_1210000_1210001_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="5.59" shape="138.63,150.81 138.29,148.14 137.18,146.21 136.61,145.86"/>
    </edge>
    <edge id=":cluster_1210000_1210001_12" function="internal">
        <lane id=":cluster_1210000_1210001_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.80" shape="138.63,150.81 138.99,129.02"/>
    </edge>
    <edge id=":cluster_1210000_1210001_13" function="internal">
        <lane id=":cluster_1210000_1210001_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.00" length="4.06" shape="138.63,150.81 139.41,146.83"/>
    </edge>
    <edge id=":cluster_1210000_1210001_20" function="internal">
        <lane id=":cluster_1210000_1210001_20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="4.25" shape="136.61,145.86 135.29,145.04 132.63,144.61"/>
    </edge>
    <edge id=":cluster_1210000_1210001_21" function="internal">
        <lane id=":cluster_1210000_1210001_21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.00" length="18.70" shape="139.41,146.83 139.70,145.36 142.70,141.50 147.63,139.24 154.49,138.57"/>
    </edge>
    <edge id=":cluster_1210000_1210001_c0" function="crossing" crossingEdges="1210000#1 -1210000#1">
        <lane id=":cluster_1210000_1210001_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="152.56,133.74 152.36,146.54" outlineShape="154.56,133.77 154.36,146.57 151.04,146.64 150.35,146.72 150.57,133.49 151.25,133.59"/>
    </edge>
    <edge id=":cluster_1210000_1210001_c1" function="crossing" crossingEdges="1210003#0 -1210003#0">
        <lane id=":cluster_1210000_1210001_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.36,130.99 143.76,131.09" outlineShape="137.39,128.99 143.79,129.09 144.07,130.47 144.95,131.61 146.19,132.36 143.72,133.09 137.32,132.99 135.32,132.96 136.21,132.35 136.85,131.48 137.24,130.36"/>
    </edge>
    <edge id=":cluster_1210000_1210001_c2" function="crossing" crossingEdges="1210001#0 -1210001#0">
        <lane id=":cluster_1210000_1210001_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="134.61,146.25 134.81,133.45" outlineShape="132.61,146.21 132.81,133.42 134.19,133.31 135.32,132.96 136.21,132.35 136.85,131.48 136.57,148.28 135.96,147.39 135.10,146.75 133.98,146.36"/>
    </edge>
    <edge id=":cluster_1210000_1210001_c3" function="crossing" crossingEdges="1210002#0 -1210002#0">
        <lane id=":cluster_1210000_1210001_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="143.46,148.89 137.07,148.79" outlineShape="143.43,150.89 137.03,150.79 136.93,149.41 136.57,148.28 135.96,147.39 135.10,146.76 137.10,146.79 143.50,146.89 145.94,147.71 144.68,148.41 143.76,149.52"/>
    </edge>
    <edge id=":cluster_1210000_1210001_w0" function="walkingarea">
        <lane id=":cluster_1210000_1210001_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.26" width="4.00" shape="143.43,150.89 146.43,150.94 154.31,149.57 154.36,146.57 151.04,146.64 148.32,146.97 146.20,147.56 144.68,148.41 143.76,149.52"/>
    </edge>
    <edge id=":cluster_1210000_1210001_w1" function="walkingarea">
        <lane id=":cluster_1210000_1210001_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.26" width="4.00" shape="154.56,133.77 154.61,130.77 146.79,129.14 143.79,129.09 144.07,130.47 144.95,131.61 146.45,132.51 148.54,133.17 151.25,133.59"/>
    </edge>
    <edge id=":cluster_1210000_1210001_w2" function="walkingarea">
        <lane id=":cluster_1210000_1210001_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="137.39,128.99 134.39,128.94 132.86,130.42 132.81,133.42 134.19,133.31 135.32,132.96 136.21,132.35 136.85,131.48 137.24,130.36"/>
    </edge>
    <edge id=":cluster_1210000_1210001_w3" function="walkingarea">
        <lane id=":cluster_1210000_1210001_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="132.61,146.21 132.56,149.21 134.03,150.74 137.03,150.79 136.93,149.41 136.57,148.28 135.96,147.39 135.10,146.75 133.98,146.36"/>
    </edge>

    <edge id="-1210000#1" from="1210002" to="cluster_1210000_1210001" name="Via crossroad 06 1" priority="11" type="highway.secondary" shape="248.27,141.70 154.46,140.17">
        <lane id="-1210000#1_0" index="0" allow="pedestrian" speed="13.89" length="91.82" width="3.00" shape="246.14,149.57 154.33,148.07"/>
        <lane id="-1210000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="91.82" shape="246.19,146.47 154.38,144.97"/>
        <lane id="-1210000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="91.82" shape="246.24,143.27 154.43,141.77"/>
    </edge>
    <edge id="-1210000#2" from="1210003" to="1210002" name="Via crossroad 06 1" priority="11" type="highway.secondary">
        <lane id="-1210000#2_0" index="0" allow="pedestrian" speed="13.89" length="30.55" width="3.00" shape="280.69,150.13 250.14,149.63"/>
        <lane id="-1210000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.55" shape="280.74,147.03 250.19,146.53"/>
        <lane id="-1210000#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.55" shape="280.79,143.83 250.24,143.33"/>
    </edge>
    <edge id="-1210001#0" from="1210004" to="cluster_1210000_1210001" name="Via crossroad 06 2" priority="11" type="highway.secondary" shape="59.57,138.63 140.41,139.94">
        <lane id="-1210001#0_0" index="0" allow="pedestrian" speed="13.89" length="71.15" width="3.00" shape="61.70,130.76 132.84,131.92"/>
        <lane id="-1210001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="71.15" shape="61.65,133.86 132.79,135.02"/>
        <lane id="-1210001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="71.15" shape="61.60,137.06 132.74,138.22"/>
    </edge>
    <edge id="-1210001#1" from="1210005" to="1210004" name="Via crossroad 06 2" priority="11" type="highway.secondary">
        <lane id="-1210001#1_0" index="0" allow="pedestrian" speed="13.89" length="57.58" width="3.00" shape="0.13,129.76 57.70,130.70"/>
        <lane id="-1210001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="57.58" shape="0.08,132.86 57.65,133.80"/>
        <lane id="-1210001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="57.58" shape="0.03,136.06 57.60,137.00"/>
    </edge>
    <edge id="-1210002#0" from="1210006" to="cluster_1210000_1210001" name="Via crossroad 06 3" priority="10" type="highway.tertiary" shape="139.14,217.94 140.41,139.94">
        <lane id="-1210002#0_0" index="0" allow="pedestrian" speed="13.89" length="65.11" width="3.00" shape="134.47,215.86 135.53,150.76"/>
        <lane id="-1210002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="65.11" shape="137.57,215.91 138.63,150.81"/>
    </edge>
    <edge id="-1210002#1" from="1210007" to="1210006" name="Via crossroad 06 3" priority="10" type="highway.tertiary">
        <lane id="-1210002#1_0" index="0" allow="pedestrian" speed="13.89" length="59.95" width="3.00" shape="133.44,279.80 134.41,219.86"/>
        <lane id="-1210002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="59.95" shape="136.54,279.85 137.51,219.91"/>
    </edge>
    <edge id="-1210003#0" from="1210008" to="cluster_1210000_1210001" name="Via crossroad 06 4" priority="10" type="highway.tertiary" shape="140.95,107.02 140.41,139.94">
        <lane id="-1210003#0_0" index="0" allow="pedestrian" speed="13.89" length="20.02" width="3.00" shape="145.62,109.10 145.29,129.12"/>
        <lane id="-1210003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="20.02" shape="142.52,109.05 142.19,129.07"/>
    </edge>
    <edge id="-1210003#1" from="1210009" to="1210008" name="Via crossroad 06 4" priority="10" type="highway.tertiary">
        <lane id="-1210003#1_0" index="0" allow="pedestrian" speed="13.89" length="105.03" width="3.00" shape="147.39,0.08 145.68,105.10"/>
        <lane id="-1210003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="105.03" shape="144.29,0.03 142.58,105.05"/>
    </edge>
    <edge id="1210000#1" from="cluster_1210000_1210001" to="1210002" name="Via crossroad 06 1" priority="11" type="highway.secondary" shape="154.46,140.17 248.27,141.70">
        <lane id="1210000#1_0" index="0" allow="pedestrian" speed="13.89" length="91.82" width="3.00" shape="154.59,132.27 246.40,133.77"/>
        <lane id="1210000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="91.82" shape="154.54,135.37 246.35,136.87"/>
        <lane id="1210000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="91.82" shape="154.49,138.57 246.30,140.07"/>
    </edge>
    <edge id="1210000#2" from="1210002" to="1210003" name="Via crossroad 06 1" priority="11" type="highway.secondary">
        <lane id="1210000#2_0" index="0" allow="pedestrian" speed="13.89" length="30.55" width="3.00" shape="250.40,133.83 280.95,134.33"/>
        <lane id="1210000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.55" shape="250.35,136.93 280.90,137.43"/>
        <lane id="1210000#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="30.55" shape="250.30,140.13 280.85,140.63"/>
    </edge>
    <edge id="1210001#0" from="cluster_1210000_1210001" to="1210004" name="Via crossroad 06 2" priority="11" type="highway.secondary" shape="140.41,139.94 59.57,138.63">
        <lane id="1210001#0_0" index="0" allow="pedestrian" speed="13.89" length="71.15" width="3.00" shape="132.58,147.71 61.44,146.56"/>
        <lane id="1210001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="71.15" shape="132.63,144.61 61.49,143.46"/>
        <lane id="1210001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="71.15" shape="132.68,141.42 61.54,140.26"/>
    </edge>
    <edge id="1210001#1" from="1210004" to="1210005" name="Via crossroad 06 2" priority="11" type="highway.secondary">
        <lane id="1210001#1_0" index="0" allow="pedestrian" speed="13.89" length="57.58" width="3.00" shape="57.44,146.50 -0.13,145.56"/>
        <lane id="1210001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="57.58" shape="57.49,143.40 -0.08,142.46"/>
        <lane id="1210001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="57.58" shape="57.54,140.20 -0.03,139.26"/>
    </edge>
    <edge id="1210002#0" from="cluster_1210000_1210001" to="1210006" name="Via crossroad 06 3" priority="10" type="highway.tertiary" shape="140.41,139.94 139.14,217.94">
        <lane id="1210002#0_0" index="0" allow="pedestrian" speed="13.89" length="65.11" width="3.00" shape="144.93,150.92 143.87,216.02"/>
        <lane id="1210002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="65.11" shape="141.83,150.87 140.77,215.97"/>
    </edge>
    <edge id="1210002#1" from="1210006" to="1210007" name="Via crossroad 06 3" priority="10" type="highway.tertiary">
        <lane id="1210002#1_0" index="0" allow="pedestrian" speed="13.89" length="59.95" width="3.00" shape="143.81,220.02 142.84,279.96"/>
        <lane id="1210002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="59.95" shape="140.71,219.97 139.74,279.91"/>
    </edge>
    <edge id="1210003#0" from="cluster_1210000_1210001" to="1210008" name="Via crossroad 06 4" priority="10" type="highway.tertiary" shape="140.41,139.94 140.95,107.02">
        <lane id="1210003#0_0" index="0" allow="pedestrian" speed="13.89" length="20.02" width="3.00" shape="135.89,128.96 136.22,108.94"/>
        <lane id="1210003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="20.02" shape="138.99,129.02 139.32,108.99"/>
    </edge>
    <edge id="1210003#1" from="1210008" to="1210009" name="Via crossroad 06 4" priority="10" type="highway.tertiary">
        <lane id="1210003#1_0" index="0" allow="pedestrian" speed="13.89" length="105.03" width="3.00" shape="136.28,104.94 137.99,-0.08"/>
        <lane id="1210003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="105.03" shape="139.38,104.99 141.09,-0.03"/>
    </edge>

    <tlLogic id="cluster_1210000_1210001" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
        <phase duration="37" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
    </tlLogic>

    <junction id="1210002" type="priority" x="248.27" y="141.70" incLanes="-1210000#2_0 -1210000#2_1 -1210000#2_2 1210000#1_0 1210000#1_1 1210000#1_2 :1210002_w1_0 :1210002_w0_0" intLanes=":1210002_0_0 :1210002_0_1 :1210002_2_0 :1210002_2_1 :1210002_c0_0 :1210002_c1_0" shape="250.12,151.13 250.42,132.33 246.42,132.27 246.12,151.07">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1210003" type="dead_end" x="280.82" y="142.23" incLanes="1210000#2_0 1210000#2_1 1210000#2_2" intLanes="" shape="280.82,142.23 280.97,132.83 280.82,142.23"/>
    <junction id="1210004" type="priority" x="59.57" y="138.63" incLanes="1210001#0_0 1210001#0_1 1210001#0_2 -1210001#1_0 -1210001#1_1 -1210001#1_2 :1210004_w1_0 :1210004_w0_0" intLanes=":1210004_0_0 :1210004_0_1 :1210004_2_0 :1210004_2_1 :1210004_c0_0 :1210004_c1_0" shape="61.42,148.06 61.72,129.26 57.72,129.20 57.42,148.00">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1210005" type="dead_end" x="0.00" y="137.66" incLanes="1210001#1_0 1210001#1_1 1210001#1_2" intLanes="" shape="-0.00,137.66 -0.15,147.06 -0.00,137.66"/>
    <junction id="1210006" type="priority" x="139.14" y="217.94" incLanes="1210002#0_0 1210002#0_1 -1210002#1_0 -1210002#1_1 :1210006_w1_0 :1210006_w0_0" intLanes=":1210006_0_0 :1210006_1_0 :1210006_c0_0 :1210006_c1_0" shape="145.37,216.04 132.97,215.84 132.91,219.84 145.31,220.04">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1210007" type="dead_end" x="138.14" y="279.88" incLanes="1210002#1_0 1210002#1_1" intLanes="" shape="138.14,279.88 144.34,279.98 138.14,279.88"/>
    <junction id="1210008" type="priority" x="140.95" y="107.02" incLanes="-1210003#1_0 -1210003#1_1 1210003#0_0 1210003#0_1 :1210008_w1_0 :1210008_w0_0" intLanes=":1210008_0_0 :1210008_1_0 :1210008_c0_0 :1210008_c1_0" shape="147.18,105.12 134.78,104.92 134.72,108.92 147.12,109.12">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1210009" type="dead_end" x="142.69" y="0.00" incLanes="1210003#1_0 1210003#1_1" intLanes="" shape="142.69,-0.00 136.49,-0.10 142.69,-0.00"/>
    <junction id="cluster_1210000_1210001" type="traffic_light" x="147.43" y="140.06" incLanes="-1210000#1_0 -1210000#1_1 -1210000#1_2 -1210003#0_0 -1210003#0_1 -1210001#0_0 -1210001#0_1 -1210001#0_2 -1210002#0_0 -1210002#0_1 :cluster_1210000_1210001_w1_0 :cluster_1210000_1210001_w2_0 :cluster_1210000_1210001_w3_0 :cluster_1210000_1210001_w0_0" intLanes=":cluster_1210000_1210001_14_0 :cluster_1210000_1210001_1_0 :cluster_1210000_1210001_1_1 :cluster_1210000_1210001_15_0 :cluster_1210000_1210001_16_0 :cluster_1210000_1210001_5_0 :cluster_1210000_1210001_17_0 :cluster_1210000_1210001_18_0 :cluster_1210000_1210001_8_0 :cluster_1210000_1210001_8_1 :cluster_1210000_1210001_19_0 :cluster_1210000_1210001_20_0 :cluster_1210000_1210001_12_0 :cluster_1210000_1210001_21_0 :cluster_1210000_1210001_c0_0 :cluster_1210000_1210001_c1_0 :cluster_1210000_1210001_c2_0 :cluster_1210000_1210001_c3_0" shape="154.31,149.57 154.61,130.77 152.22,130.69 150.25,130.53 148.73,130.30 147.65,129.99 147.00,129.61 146.79,129.14 134.39,128.94 134.21,129.77 134.00,130.06 133.70,130.26 133.32,130.38 132.86,130.42 132.56,149.21 133.39,149.39 133.68,149.61 133.88,149.90 134.00,150.28 134.03,150.74 146.43,150.94 147.32,150.12 148.41,149.85 149.94,149.66 151.91,149.57">
        <request index="0"  response="100100000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="010110100000000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="010110000001000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001110001111000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001100000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="101000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="011001011100001110" foes="011001011100001110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="010100000001010000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="010110000001000000" foes="010111000001111000" cont="0"/>
        <request index="10" response="110010000001000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="100100011100101110" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>

    <junction id=":cluster_1210000_1210001_14_0" type="internal" x="144.31" y="146.91" incLanes=":cluster_1210000_1210001_0_0" intLanes=":cluster_1210000_1210001_5_0 :cluster_1210000_1210001_10_0 :cluster_1210000_1210001_c0_0 :cluster_1210000_1210001_c3_0"/>
    <junction id=":cluster_1210000_1210001_15_0" type="internal" x="148.26" y="140.96" incLanes=":cluster_1210000_1210001_3_0 -1210001#0_1 -1210001#0_2" intLanes=":cluster_1210000_1210001_5_0 :cluster_1210000_1210001_6_0 :cluster_1210000_1210001_7_0 :cluster_1210000_1210001_8_0 :cluster_1210000_1210001_8_1 :cluster_1210000_1210001_12_0 :cluster_1210000_1210001_13_0 :cluster_1210000_1210001_c0_0 :cluster_1210000_1210001_c1_0"/>
    <junction id=":cluster_1210000_1210001_16_0" type="internal" x="150.54" y="135.03" incLanes=":cluster_1210000_1210001_4_0" intLanes=":cluster_1210000_1210001_8_0 :cluster_1210000_1210001_8_1 :cluster_1210000_1210001_13_0 :cluster_1210000_1210001_c0_0 :cluster_1210000_1210001_c1_0"/>
    <junction id=":cluster_1210000_1210001_17_0" type="internal" x="141.43" y="134.71" incLanes=":cluster_1210000_1210001_6_0 -1210002#0_1" intLanes=":cluster_1210000_1210001_1_0 :cluster_1210000_1210001_1_1 :cluster_1210000_1210001_3_0 :cluster_1210000_1210001_8_0 :cluster_1210000_1210001_8_1 :cluster_1210000_1210001_10_0 :cluster_1210000_1210001_11_0 :cluster_1210000_1210001_12_0 :cluster_1210000_1210001_c1_0 :cluster_1210000_1210001_c2_0"/>
    <junction id=":cluster_1210000_1210001_18_0" type="internal" x="137.74" y="133.00" incLanes=":cluster_1210000_1210001_7_0" intLanes=":cluster_1210000_1210001_3_0 :cluster_1210000_1210001_12_0 :cluster_1210000_1210001_c1_0 :cluster_1210000_1210001_c2_0"/>
    <junction id=":cluster_1210000_1210001_19_0" type="internal" x="136.46" y="138.99" incLanes=":cluster_1210000_1210001_10_0 -1210000#1_1 -1210000#1_2" intLanes=":cluster_1210000_1210001_0_0 :cluster_1210000_1210001_1_0 :cluster_1210000_1210001_1_1 :cluster_1210000_1210001_5_0 :cluster_1210000_1210001_6_0 :cluster_1210000_1210001_12_0 :cluster_1210000_1210001_13_0 :cluster_1210000_1210001_c2_0 :cluster_1210000_1210001_c3_0"/>
    <junction id=":cluster_1210000_1210001_20_0" type="internal" x="136.61" y="145.86" incLanes=":cluster_1210000_1210001_11_0" intLanes=":cluster_1210000_1210001_1_0 :cluster_1210000_1210001_1_1 :cluster_1210000_1210001_6_0 :cluster_1210000_1210001_c2_0 :cluster_1210000_1210001_c3_0"/>
    <junction id=":cluster_1210000_1210001_21_0" type="internal" x="139.41" y="146.83" incLanes=":cluster_1210000_1210001_13_0 -1210003#0_1" intLanes=":cluster_1210000_1210001_1_0 :cluster_1210000_1210001_1_1 :cluster_1210000_1210001_3_0 :cluster_1210000_1210001_4_0 :cluster_1210000_1210001_5_0 :cluster_1210000_1210001_8_0 :cluster_1210000_1210001_8_1 :cluster_1210000_1210001_10_0 :cluster_1210000_1210001_c0_0 :cluster_1210000_1210001_c3_0"/>

    <connection from="-1210000#1" to="1210002#0" fromLane="1" toLane="1" via=":cluster_1210000_1210001_0_0" tl="cluster_1210000_1210001" linkIndex="0" dir="r" state="o"/>
    <connection from="-1210000#1" to="1210001#0" fromLane="1" toLane="1" via=":cluster_1210000_1210001_1_0" tl="cluster_1210000_1210001" linkIndex="1" dir="s" state="o"/>
    <connection from="-1210000#1" to="1210001#0" fromLane="2" toLane="2" via=":cluster_1210000_1210001_1_1" tl="cluster_1210000_1210001" linkIndex="2" dir="s" state="o"/>
    <connection from="-1210000#1" to="1210003#0" fromLane="2" toLane="1" via=":cluster_1210000_1210001_3_0" tl="cluster_1210000_1210001" linkIndex="3" dir="l" state="o"/>
    <connection from="-1210000#2" to="-1210000#1" fromLane="1" toLane="1" via=":1210002_0_0" dir="s" state="M"/>
    <connection from="-1210000#2" to="-1210000#1" fromLane="2" toLane="2" via=":1210002_0_1" dir="s" state="M"/>
    <connection from="-1210001#0" to="1210003#0" fromLane="1" toLane="1" via=":cluster_1210000_1210001_7_0" tl="cluster_1210000_1210001" linkIndex="7" dir="r" state="o"/>
    <connection from="-1210001#0" to="1210000#1" fromLane="1" toLane="1" via=":cluster_1210000_1210001_8_0" tl="cluster_1210000_1210001" linkIndex="8" dir="s" state="o"/>
    <connection from="-1210001#0" to="1210000#1" fromLane="2" toLane="2" via=":cluster_1210000_1210001_8_1" tl="cluster_1210000_1210001" linkIndex="9" dir="s" state="o"/>
    <connection from="-1210001#0" to="1210002#0" fromLane="2" toLane="1" via=":cluster_1210000_1210001_10_0" tl="cluster_1210000_1210001" linkIndex="10" dir="l" state="o"/>
    <connection from="-1210001#1" to="-1210001#0" fromLane="1" toLane="1" via=":1210004_2_0" dir="s" state="M"/>
    <connection from="-1210001#1" to="-1210001#0" fromLane="2" toLane="2" via=":1210004_2_1" dir="s" state="M"/>
    <connection from="-1210002#0" to="1210001#0" fromLane="1" toLane="1" via=":cluster_1210000_1210001_11_0" tl="cluster_1210000_1210001" linkIndex="11" dir="r" state="o"/>
    <connection from="-1210002#0" to="1210003#0" fromLane="1" toLane="1" via=":cluster_1210000_1210001_12_0" tl="cluster_1210000_1210001" linkIndex="12" dir="s" state="o"/>
    <connection from="-1210002#0" to="1210000#1" fromLane="1" toLane="2" via=":cluster_1210000_1210001_13_0" tl="cluster_1210000_1210001" linkIndex="13" dir="l" state="o"/>
    <connection from="-1210002#1" to="-1210002#0" fromLane="1" toLane="1" via=":1210006_1_0" dir="s" state="M"/>
    <connection from="-1210003#0" to="1210000#1" fromLane="1" toLane="1" via=":cluster_1210000_1210001_4_0" tl="cluster_1210000_1210001" linkIndex="4" dir="r" state="o"/>
    <connection from="-1210003#0" to="1210002#0" fromLane="1" toLane="1" via=":cluster_1210000_1210001_5_0" tl="cluster_1210000_1210001" linkIndex="5" dir="s" state="o"/>
    <connection from="-1210003#0" to="1210001#0" fromLane="1" toLane="2" via=":cluster_1210000_1210001_6_0" tl="cluster_1210000_1210001" linkIndex="6" dir="l" state="o"/>
    <connection from="-1210003#1" to="-1210003#0" fromLane="1" toLane="1" via=":1210008_0_0" dir="s" state="M"/>
    <connection from="1210000#1" to="1210000#2" fromLane="1" toLane="1" via=":1210002_2_0" dir="s" state="M"/>
    <connection from="1210000#1" to="1210000#2" fromLane="2" toLane="2" via=":1210002_2_1" dir="s" state="M"/>
    <connection from="1210001#0" to="1210001#1" fromLane="1" toLane="1" via=":1210004_0_0" dir="s" state="M"/>
    <connection from="1210001#0" to="1210001#1" fromLane="2" toLane="2" via=":1210004_0_1" dir="s" state="M"/>
    <connection from="1210002#0" to="1210002#1" fromLane="1" toLane="1" via=":1210006_0_0" dir="s" state="M"/>
    <connection from="1210003#0" to="1210003#1" fromLane="1" toLane="1" via=":1210008_1_0" dir="s" state="M"/>

    <connection from=":1210002_0" to="-1210000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1210002_0" to="-1210000#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1210002_2" to="1210000#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1210002_2" to="1210000#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1210004_0" to="1210001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1210004_0" to="1210001#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1210004_2" to="-1210001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1210004_2" to="-1210001#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1210006_0" to="1210002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1210006_1" to="-1210002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1210008_0" to="-1210003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1210008_1" to="1210003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_0" to="1210002#0" fromLane="0" toLane="1" via=":cluster_1210000_1210001_14_0" dir="r" state="m"/>
    <connection from=":cluster_1210000_1210001_14" to="1210002#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1210000_1210001_1" to="1210001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_1" to="1210001#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_3" to="1210003#0" fromLane="0" toLane="1" via=":cluster_1210000_1210001_15_0" dir="l" state="m"/>
    <connection from=":cluster_1210000_1210001_15" to="1210003#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1210000_1210001_4" to="1210000#1" fromLane="0" toLane="1" via=":cluster_1210000_1210001_16_0" dir="r" state="m"/>
    <connection from=":cluster_1210000_1210001_16" to="1210000#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1210000_1210001_5" to="1210002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_6" to="1210001#0" fromLane="0" toLane="2" via=":cluster_1210000_1210001_17_0" dir="l" state="m"/>
    <connection from=":cluster_1210000_1210001_17" to="1210001#0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":cluster_1210000_1210001_7" to="1210003#0" fromLane="0" toLane="1" via=":cluster_1210000_1210001_18_0" dir="r" state="m"/>
    <connection from=":cluster_1210000_1210001_18" to="1210003#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1210000_1210001_8" to="1210000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_8" to="1210000#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_10" to="1210002#0" fromLane="0" toLane="1" via=":cluster_1210000_1210001_19_0" dir="l" state="m"/>
    <connection from=":cluster_1210000_1210001_19" to="1210002#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1210000_1210001_11" to="1210001#0" fromLane="0" toLane="1" via=":cluster_1210000_1210001_20_0" dir="r" state="m"/>
    <connection from=":cluster_1210000_1210001_20" to="1210001#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1210000_1210001_12" to="1210003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_13" to="1210000#1" fromLane="0" toLane="2" via=":cluster_1210000_1210001_21_0" dir="l" state="m"/>
    <connection from=":cluster_1210000_1210001_21" to="1210000#1" fromLane="0" toLane="2" dir="l" state="m"/>

    <connection from=":1210002_c0" to=":1210002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210002_c1" to=":1210002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210002_w0" to=":1210002_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1210002_w0" to="-1210000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1210000#2" to=":1210002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210002_w1" to=":1210002_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1210002_w1" to="1210000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1210000#1" to=":1210002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210003_w0" to="-1210000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1210000#2" to=":1210003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210004_c0" to=":1210004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210004_c1" to=":1210004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210004_w0" to=":1210004_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1210004_w0" to="1210001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1210001#0" to=":1210004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210004_w1" to=":1210004_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1210004_w1" to="-1210001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1210001#1" to=":1210004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210005_w0" to="-1210001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1210001#1" to=":1210005_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210006_c0" to=":1210006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210006_c1" to=":1210006_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210006_w0" to=":1210006_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1210006_w0" to="1210002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1210002#0" to=":1210006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210006_w1" to=":1210006_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1210006_w1" to="-1210002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1210002#1" to=":1210006_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210007_w0" to="-1210002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1210002#1" to=":1210007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210008_c0" to=":1210008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210008_c1" to=":1210008_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210008_w0" to=":1210008_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1210008_w0" to="-1210003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1210003#1" to=":1210008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210008_w1" to=":1210008_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1210008_w1" to="1210003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1210003#0" to=":1210008_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1210009_w0" to="-1210003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1210003#1" to=":1210009_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_c0" to=":cluster_1210000_1210001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_c1" to=":cluster_1210000_1210001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_c2" to=":cluster_1210000_1210001_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_c3" to=":cluster_1210000_1210001_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_w0" to=":cluster_1210000_1210001_c3" fromLane="0" toLane="0" tl="cluster_1210000_1210001" linkIndex="17" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_w0" to="1210002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1210000#1" to=":cluster_1210000_1210001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_w1" to=":cluster_1210000_1210001_c0" fromLane="0" toLane="0" tl="cluster_1210000_1210001" linkIndex="14" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_w1" to="1210000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1210003#0" to=":cluster_1210000_1210001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_w2" to=":cluster_1210000_1210001_c1" fromLane="0" toLane="0" tl="cluster_1210000_1210001" linkIndex="15" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_w2" to="1210003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1210001#0" to=":cluster_1210000_1210001_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_w3" to=":cluster_1210000_1210001_c2" fromLane="0" toLane="0" tl="cluster_1210000_1210001" linkIndex="16" dir="s" state="M"/>
    <connection from=":cluster_1210000_1210001_w3" to="1210001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1210002#0" to=":cluster_1210000_1210001_w3" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
