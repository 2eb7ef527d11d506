<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_heldout_03, osm/parma.osm cropped to bbox 10.3860690,44.7648710,10.3898710,44.7675700, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-609696.89,-4957778.06" convBoundary="0.00,0.00,280.83,279.87" origBoundary="10.386196,44.764961,10.389744,44.767480" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.primary" priority="12" numLanes="2" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>
    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1480001_0" function="internal">
        <lane id=":1480001_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="174.55,148.51 170.55,148.44"/>
        <lane id=":1480001_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="174.61,145.31 170.61,145.25"/>
        <lane id=":1480001_0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="174.66,142.11 170.66,142.05"/>
    </edge>
    <edge id=":1480001_3" function="internal">
        <lane id=":1480001_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="170.83,132.45 174.83,132.52"/>
        <lane id=":1480001_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="170.77,135.65 174.77,135.71"/>
        <lane id=":1480001_3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="170.72,138.85 174.72,138.91"/>
    </edge>
    <edge id=":1480001_c0" function="crossing" crossingEdges="-1480000#0 1480000#0">
        <lane id=":1480001_c0_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="172.85,130.88 172.53,150.08" outlineShape="174.85,130.92 174.53,150.11 170.49,152.04 170.48,153.04 174.47,153.11 174.53,150.11 170.53,150.04 174.53,150.11 170.53,150.04 170.85,130.85 174.86,130.82 174.91,127.92 170.91,127.85 170.85,130.85"/>
    </edge>
    <edge id=":1480001_c1" function="crossing" crossingEdges="1480000#1 -1480000#1">
        <lane id=":1480001_c1_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="172.53,150.08 172.85,130.88" outlineShape="170.53,150.04 170.86,130.75 174.85,130.92 174.91,127.92 170.91,127.85 170.85,130.85 174.85,130.92 174.53,150.11 170.53,150.04 170.48,153.04 174.47,153.11 174.53,150.11"/>
    </edge>
    <edge id=":1480001_w0" function="walkingarea">
        <lane id=":1480001_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="174.53,150.11 170.53,150.04 170.48,153.04 174.47,153.11 174.53,150.11 170.53,150.04"/>
    </edge>
    <edge id=":1480001_w1" function="walkingarea">
        <lane id=":1480001_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="170.85,130.85 174.85,130.92 174.91,127.92 170.91,127.85 170.85,130.85 174.85,130.92"/>
    </edge>
    <edge id=":1480002_w0" function="walkingarea">
        <lane id=":1480002_w0_0" index="0" allow="pedestrian" speed="2.78" length="22.20" width="3.00" shape="280.67,151.93 280.61,154.93 281.05,129.73 280.99,132.73"/>
    </edge>
    <edge id=":1480003_0" function="internal">
        <lane id=":1480003_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="95.46,147.16 91.46,147.09"/>
        <lane id=":1480003_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="95.52,143.96 91.52,143.90"/>
        <lane id=":1480003_0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="95.57,140.76 91.57,140.70"/>
    </edge>
    <edge id=":1480003_3" function="internal">
        <lane id=":1480003_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="91.74,131.10 95.74,131.17"/>
        <lane id=":1480003_3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="91.68,134.30 95.68,134.36"/>
        <lane id=":1480003_3_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="91.63,137.50 95.63,137.56"/>
    </edge>
    <edge id=":1480003_c0" function="crossing" crossingEdges="1480001#1 -1480001#1">
        <lane id=":1480003_c0_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="93.76,129.53 93.44,148.73" outlineShape="95.76,129.57 95.44,148.76 91.44,148.69 95.44,148.76 91.44,148.69 91.76,129.50 95.76,129.57 95.77,129.47"/>
    </edge>
    <edge id=":1480003_c1" function="crossing" crossingEdges="-1480001#0 1480001#0">
        <lane id=":1480003_c1_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="93.44,148.73 93.76,129.53" outlineShape="91.44,148.69 91.76,129.50 95.76,129.57 95.81,126.57 91.81,126.50 91.77,129.40 95.76,129.57 95.44,148.76 95.43,148.86"/>
    </edge>
    <edge id=":1480003_w0" function="walkingarea">
        <lane id=":1480003_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="95.44,148.76 91.44,148.69 91.39,151.69 95.38,151.76 95.44,148.76 91.44,148.69"/>
    </edge>
    <edge id=":1480003_w1" function="walkingarea">
        <lane id=":1480003_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="91.76,129.50 95.76,129.57 95.81,126.57 91.81,126.50 91.76,129.50 95.76,129.57"/>
    </edge>
    <edge id=":1480004_w0" function="walkingarea">
        <lane id=":1480004_w0_0" index="0" allow="pedestrian" speed="2.78" length="22.20" width="3.00" shape="0.16,127.94 0.21,124.94 -0.21,150.14 -0.16,147.14"/>
    </edge>
    <edge id=":1480006_0" function="internal">
        <lane id=":1480006_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="144.00,211.30 143.94,215.30"/>
        <lane id=":1480006_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="140.80,211.25 140.74,215.25"/>
    </edge>
    <edge id=":1480006_2" function="internal">
        <lane id=":1480006_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="134.34,215.14 134.40,211.14"/>
        <lane id=":1480006_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="137.54,215.19 137.60,211.19"/>
    </edge>
    <edge id=":1480006_c0" function="crossing" crossingEdges="-1480002#1 1480002#1">
        <lane id=":1480006_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="132.77,213.11 145.57,213.33" outlineShape="132.80,211.11 145.60,211.33 145.53,215.33 148.53,215.38 148.60,211.38 145.70,211.33 145.54,215.33 132.74,215.11 132.80,211.11 129.81,211.06 129.74,215.06 132.74,215.11"/>
    </edge>
    <edge id=":1480006_c1" function="crossing" crossingEdges="1480002#2 -1480002#2">
        <lane id=":1480006_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="145.57,213.33 132.77,213.11" outlineShape="145.63,215.33 132.74,215.11 132.81,211.11 132.74,215.11 132.81,211.11 145.60,211.33 145.53,215.33 148.53,215.38 148.60,211.38 145.60,211.33"/>
    </edge>
    <edge id=":1480006_w0" function="walkingarea">
        <lane id=":1480006_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="145.60,211.33 145.53,215.33 148.53,215.38 148.60,211.38 145.60,211.33 145.54,215.33"/>
    </edge>
    <edge id=":1480006_w1" function="walkingarea">
        <lane id=":1480006_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="132.74,215.11 132.80,211.11 129.81,211.06 129.74,215.06 132.74,215.11 132.81,211.11"/>
    </edge>
    <edge id=":1480007_w0" function="walkingarea">
        <lane id=":1480007_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="131.63,279.76 128.63,279.71 147.43,280.03 144.43,279.98"/>
    </edge>
    <edge id=":1480009_0" function="internal">
        <lane id=":1480009_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="146.52,63.56 146.46,67.56"/>
        <lane id=":1480009_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="143.32,63.51 143.26,67.51"/>
    </edge>
    <edge id=":1480009_2" function="internal">
        <lane id=":1480009_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="136.86,67.40 136.92,63.40"/>
        <lane id=":1480009_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="140.06,67.45 140.12,63.45"/>
    </edge>
    <edge id=":1480009_c0" function="crossing" crossingEdges="1480003#2 -1480003#2">
        <lane id=":1480009_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="135.29,65.37 148.09,65.59" outlineShape="135.33,63.37 148.12,63.59 148.05,67.59 148.12,63.59 148.05,67.59 135.26,67.37"/>
    </edge>
    <edge id=":1480009_c1" function="crossing" crossingEdges="-1480003#1 1480003#1">
        <lane id=":1480009_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="148.09,65.59 135.29,65.37" outlineShape="148.05,67.59 135.16,67.37 135.33,63.37 132.33,63.32 132.26,67.32 135.26,67.37 135.33,63.37 148.12,63.59 148.22,63.59"/>
    </edge>
    <edge id=":1480009_w0" function="walkingarea">
        <lane id=":1480009_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="148.12,63.59 148.06,67.59 151.05,67.64 151.12,63.64 148.12,63.59 148.05,67.59"/>
    </edge>
    <edge id=":1480009_w1" function="walkingarea">
        <lane id=":1480009_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="135.26,67.37 135.33,63.37 132.33,63.32 132.26,67.32 135.26,67.37 135.32,63.37"/>
    </edge>
    <edge id=":1480010_w0" function="walkingarea">
        <lane id=":1480010_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="149.21,0.11 152.21,0.16 133.41,-0.16 136.41,-0.11"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_0" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.74" length="5.50" shape="151.18,148.11 148.51,148.44 146.58,149.54 146.27,150.03"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_1" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.80" shape="151.18,148.11 129.38,147.74"/>
        <lane id=":cluster_1480000_1480005_1480008_1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.80" shape="151.24,144.92 129.44,144.54"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_3" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.01" length="10.12" shape="151.29,141.72 145.84,140.64 142.25,137.83"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_16" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.74" length="4.26" shape="146.27,150.03 145.41,151.39 144.98,154.01"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_17" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.01" length="12.68" shape="142.25,137.83 141.99,137.63 139.73,132.69 139.06,125.80"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_4" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="5.59" shape="145.46,125.91 145.80,128.59 146.91,130.51 147.48,130.87"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_5" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="28.10" shape="145.46,125.91 144.98,154.01"/>
        <lane id=":cluster_1480000_1480005_1480008_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="28.10" shape="142.26,125.86 141.78,153.96"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_7" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.01" length="6.25" shape="142.26,125.86 141.45,132.06"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_18" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="4.25" shape="147.48,130.87 148.79,131.69 151.46,132.12"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_19" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="10.01" length="16.55" shape="141.45,132.06 141.36,132.71 138.94,137.58 134.98,140.46 129.49,141.34"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_8" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="5.59" shape="129.66,131.74 132.33,131.41 134.26,130.30 134.61,129.73"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_9" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.80" shape="129.66,131.74 151.46,132.12"/>
        <lane id=":cluster_1480000_1480005_1480008_9_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="21.80" shape="129.60,134.94 151.40,135.32"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_11" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.99" length="10.13" shape="129.55,138.14 135.00,139.21 138.62,142.02"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_20" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.76" length="4.25" shape="134.61,129.73 135.44,128.41 135.86,125.75"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_21" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.99" length="12.58" shape="138.62,142.02 138.85,142.20 141.11,147.12 141.78,153.96"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_12" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.74" length="5.52" shape="135.38,153.85 135.04,151.22 133.93,149.32 133.36,148.97"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_13" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="28.10" shape="135.38,153.85 135.86,125.75"/>
        <lane id=":cluster_1480000_1480005_1480008_13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="28.10" shape="138.58,153.90 139.06,125.80"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_15" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_15_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.99" length="6.21" shape="138.58,153.90 139.39,147.74"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_22" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_22_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.74" length="4.24" shape="133.36,148.97 132.05,148.16 129.38,147.74"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_23" function="internal">
        <lane id=":cluster_1480000_1480005_1480008_23_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.99" length="16.51" shape="139.39,147.74 139.48,147.09 141.90,142.26 145.86,139.40 151.35,138.52"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_c0" function="crossing" crossingEdges="-1480000#1 1480000#1">
        <lane id=":cluster_1480000_1480005_1480008_c0_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="149.48,130.48 149.16,149.68" outlineShape="151.49,130.42 151.16,149.71 149.78,149.81 148.65,150.16 147.76,150.76 147.12,151.60 147.52,128.45 148.13,129.33 148.99,129.97 150.11,130.37"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_c1" function="crossing" crossingEdges="1480003#1 -1480003#1">
        <lane id=":cluster_1480000_1480005_1480008_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="134.23,127.72 147.03,127.94" outlineShape="134.26,125.72 147.06,125.94 147.16,127.32 147.52,128.45 148.13,129.33 148.99,129.97 132.19,129.69 133.08,129.08 133.72,128.21 134.11,127.10"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_c2" function="crossing" crossingEdges="-1480001#1 1480001#1">
        <lane id=":cluster_1480000_1480005_1480008_c2_0" index="0" allow="pedestrian" speed="2.78" length="19.20" width="4.00" shape="131.36,149.38 131.68,130.18" outlineShape="129.36,149.34 129.68,130.15 129.69,130.05 129.68,130.15 131.06,130.04 132.19,129.69 133.08,129.08 133.72,128.22 133.32,151.37 132.71,150.50 131.85,149.87 130.73,149.49"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_c3" function="crossing" crossingEdges="1480002#1 -1480002#1">
        <lane id=":cluster_1480000_1480005_1480008_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="146.61,152.04 133.81,151.82" outlineShape="146.58,154.04 133.78,153.82 133.68,152.47 133.32,151.37 132.71,150.50 131.85,149.87 131.58,149.78 148.92,150.08 148.65,150.16 147.76,150.76 147.12,151.60 146.73,152.70"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_w0" function="walkingarea">
        <lane id=":cluster_1480000_1480005_1480008_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.63" width="4.00" shape="146.58,154.04 149.58,154.09 151.11,152.71 151.16,149.71 149.78,149.81 148.65,150.16 147.76,150.76 147.12,151.60 146.73,152.70"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_w1" function="walkingarea">
        <lane id=":cluster_1480000_1480005_1480008_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="151.48,130.52 151.53,127.52 150.06,125.99 147.06,125.94 147.16,127.32 147.52,128.45 148.13,129.33 148.99,129.97 150.11,130.37"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_w2" function="walkingarea">
        <lane id=":cluster_1480000_1480005_1480008_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="134.26,125.72 131.26,125.67 129.74,127.15 129.68,130.15 131.06,130.04 132.19,129.69 133.08,129.08 133.72,128.21 134.11,127.10"/>
    </edge>
    <edge id=":cluster_1480000_1480005_1480008_w3" function="walkingarea">
        <lane id=":cluster_1480000_1480005_1480008_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.62" width="4.00" shape="129.36,149.34 129.31,152.34 130.78,153.77 133.78,153.82 133.68,152.47 133.32,151.37 132.71,150.50 131.85,149.87 130.73,149.49"/>
    </edge>

    <edge id="-1480000#0" from="1480001" to="1480002" name="Via heldout 03 1" priority="12" type="highway.primary">
        <lane id="-1480000#0_0" index="0" allow="pedestrian" speed="13.89" length="106.16" width="3.00" shape="174.88,129.42 281.02,131.23"/>
        <lane id="-1480000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="106.16" shape="174.83,132.52 280.97,134.33"/>
        <lane id="-1480000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="106.16" shape="174.77,135.71 280.91,137.53"/>
        <lane id="-1480000#0_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="106.16" shape="174.72,138.91 280.86,140.73"/>
    </edge>
    <edge id="-1480000#1" from="cluster_1480000_1480005_1480008" to="1480001" name="Via heldout 03 1" priority="12" type="highway.primary">
        <lane id="-1480000#1_0" index="0" allow="pedestrian" speed="13.89" length="19.37" width="3.00" shape="151.51,129.02 170.88,129.35"/>
        <lane id="-1480000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="19.37" shape="151.46,132.12 170.83,132.45"/>
        <lane id="-1480000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="19.37" shape="151.40,135.32 170.77,135.65"/>
        <lane id="-1480000#1_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="19.37" shape="151.35,138.52 170.72,138.85"/>
    </edge>
    <edge id="-1480001#0" from="1480003" to="1480004" name="Via heldout 03 2" priority="12" type="highway.primary">
        <lane id="-1480001#0_0" index="0" allow="pedestrian" speed="13.89" length="91.61" width="3.00" shape="91.41,150.19 -0.19,148.64"/>
        <lane id="-1480001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="91.61" shape="91.46,147.09 -0.14,145.54"/>
        <lane id="-1480001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="91.61" shape="91.52,143.90 -0.08,142.34"/>
        <lane id="-1480001#0_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="91.61" shape="91.57,140.70 -0.03,139.14"/>
    </edge>
    <edge id="-1480001#1" from="cluster_1480000_1480005_1480008" to="1480003" name="Via heldout 03 2" priority="12" type="highway.primary">
        <lane id="-1480001#1_0" index="0" allow="pedestrian" speed="13.89" length="33.93" width="3.00" shape="129.33,150.84 95.41,150.26"/>
        <lane id="-1480001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.93" shape="129.38,147.74 95.46,147.16"/>
        <lane id="-1480001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.93" shape="129.44,144.54 95.52,143.96"/>
        <lane id="-1480001#1_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.93" shape="129.49,141.34 95.57,140.76"/>
    </edge>
    <edge id="-1480002#1" from="1480006" to="cluster_1480000_1480005_1480008" name="Via heldout 03 3" priority="11" type="highway.secondary" shape="139.17,213.22 140.18,153.93">
        <lane id="-1480002#1_0" index="0" allow="pedestrian" speed="13.89" length="57.30" width="3.00" shape="131.31,211.09 132.28,153.80"/>
        <lane id="-1480002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="57.30" shape="134.40,211.14 135.38,153.85"/>
        <lane id="-1480002#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="57.30" shape="137.60,211.19 138.58,153.90"/>
    </edge>
    <edge id="-1480002#2" from="1480007" to="1480006" name="Via heldout 03 3" priority="11" type="highway.secondary">
        <lane id="-1480002#2_0" index="0" allow="pedestrian" speed="13.89" length="64.66" width="3.00" shape="130.13,279.73 131.24,215.08"/>
        <lane id="-1480002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="64.66" shape="133.23,279.79 134.34,215.14"/>
        <lane id="-1480002#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="64.66" shape="136.43,279.84 137.54,215.19"/>
    </edge>
    <edge id="-1480003#1" from="1480009" to="cluster_1480000_1480005_1480008" name="Via heldout 03 4" priority="11" type="highway.secondary" shape="141.69,65.48 140.66,125.95">
        <lane id="-1480003#1_0" index="0" allow="pedestrian" speed="13.89" length="58.36" width="3.00" shape="149.55,67.61 148.56,125.97"/>
        <lane id="-1480003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="58.36" shape="146.46,67.56 145.46,125.91"/>
        <lane id="-1480003#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="58.36" shape="143.26,67.51 142.26,125.86"/>
    </edge>
    <edge id="-1480003#2" from="1480010" to="1480009" name="Via heldout 03 4" priority="11" type="highway.secondary">
        <lane id="-1480003#2_0" index="0" allow="pedestrian" speed="13.89" length="63.49" width="3.00" shape="150.71,0.14 149.62,63.62"/>
        <lane id="-1480003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="63.49" shape="147.61,0.08 146.52,63.56"/>
        <lane id="-1480003#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="63.49" shape="144.41,0.03 143.32,63.51"/>
    </edge>
    <edge id="1480000#0" from="1480002" to="1480001" name="Via heldout 03 1" priority="12" type="highway.primary">
        <lane id="1480000#0_0" index="0" allow="pedestrian" speed="13.89" length="106.16" width="3.00" shape="280.64,153.43 174.50,151.61"/>
        <lane id="1480000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="106.16" shape="280.69,150.33 174.55,148.51"/>
        <lane id="1480000#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="106.16" shape="280.75,147.13 174.61,145.31"/>
        <lane id="1480000#0_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="106.16" shape="280.80,143.93 174.66,142.11"/>
    </edge>
    <edge id="1480000#1" from="1480001" to="cluster_1480000_1480005_1480008" name="Via heldout 03 1" priority="12" type="highway.primary">
        <lane id="1480000#1_0" index="0" allow="pedestrian" speed="13.89" length="19.37" width="3.00" shape="170.50,151.54 151.13,151.21"/>
        <lane id="1480000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="19.37" shape="170.55,148.44 151.18,148.11"/>
        <lane id="1480000#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="19.37" shape="170.61,145.25 151.24,144.92"/>
        <lane id="1480000#1_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="19.37" shape="170.66,142.05 151.29,141.72"/>
    </edge>
    <edge id="1480001#0" from="1480004" to="1480003" name="Via heldout 03 2" priority="12" type="highway.primary">
        <lane id="1480001#0_0" index="0" allow="pedestrian" speed="13.89" length="91.61" width="3.00" shape="0.19,126.44 91.79,128.00"/>
        <lane id="1480001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="91.61" shape="0.14,129.54 91.74,131.10"/>
        <lane id="1480001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="91.61" shape="0.08,132.74 91.68,134.30"/>
        <lane id="1480001#0_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="91.61" shape="0.03,135.94 91.63,137.50"/>
    </edge>
    <edge id="1480001#1" from="1480003" to="cluster_1480000_1480005_1480008" name="Via heldout 03 2" priority="12" type="highway.primary">
        <lane id="1480001#1_0" index="0" allow="pedestrian" speed="13.89" length="33.93" width="3.00" shape="95.79,128.07 129.71,128.65"/>
        <lane id="1480001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.93" shape="95.74,131.17 129.66,131.74"/>
        <lane id="1480001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.93" shape="95.68,134.36 129.60,134.94"/>
        <lane id="1480001#1_3" index="3" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.93" shape="95.63,137.56 129.55,138.14"/>
    </edge>
    <edge id="1480002#1" from="cluster_1480000_1480005_1480008" to="1480006" name="Via heldout 03 3" priority="11" type="highway.secondary" shape="140.18,153.93 139.17,213.22">
        <lane id="1480002#1_0" index="0" allow="pedestrian" speed="13.89" length="57.30" width="3.00" shape="148.08,154.06 147.10,211.35"/>
        <lane id="1480002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="57.30" shape="144.98,154.01 144.00,211.30"/>
        <lane id="1480002#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="57.30" shape="141.78,153.96 140.80,211.25"/>
    </edge>
    <edge id="1480002#2" from="1480006" to="1480007" name="Via heldout 03 3" priority="11" type="highway.secondary">
        <lane id="1480002#2_0" index="0" allow="pedestrian" speed="13.89" length="64.66" width="3.00" shape="147.03,215.35 145.93,280.01"/>
        <lane id="1480002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="64.66" shape="143.94,215.30 142.83,279.95"/>
        <lane id="1480002#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="64.66" shape="140.74,215.25 139.63,279.90"/>
    </edge>
    <edge id="1480003#1" from="cluster_1480000_1480005_1480008" to="1480009" name="Via heldout 03 4" priority="11" type="highway.secondary" shape="140.66,125.95 141.69,65.48">
        <lane id="1480003#1_0" index="0" allow="pedestrian" speed="13.89" length="58.36" width="3.00" shape="132.76,125.70 133.76,67.35"/>
        <lane id="1480003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="58.36" shape="135.86,125.75 136.86,67.40"/>
        <lane id="1480003#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="58.36" shape="139.06,125.80 140.06,67.45"/>
    </edge>
    <edge id="1480003#2" from="1480009" to="1480010" name="Via heldout 03 4" priority="11" type="highway.secondary">
        <lane id="1480003#2_0" index="0" allow="pedestrian" speed="13.89" length="63.49" width="3.00" shape="133.83,63.35 134.91,-0.14"/>
        <lane id="1480003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="63.49" shape="136.92,63.40 138.01,-0.08"/>
        <lane id="1480003#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="63.49" shape="140.12,63.45 141.21,-0.03"/>
    </edge>

    <tlLogic id="cluster_1480000_1480005_1480008" type="static" programID="0" offset="0">
        <phase duration="33" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrrrrrr"/>
        <phase duration="32" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>

    <junction id="1480001" type="priority" x="172.69" y="140.48" incLanes="1480000#0_0 1480000#0_1 1480000#0_2 1480000#0_3 -1480000#1_0 -1480000#1_1 -1480000#1_2 -1480000#1_3 :1480001_w1_0 :1480001_w0_0" intLanes=":1480001_0_0 :1480001_0_1 :1480001_0_2 :1480001_3_0 :1480001_3_1 :1480001_3_2 :1480001_c0_0 :1480001_c1_0" shape="174.47,153.11 174.91,127.92 170.91,127.85 170.48,153.04">
        <request index="0" response="00000000" foes="11000000" cont="0"/>
        <request index="1" response="00000000" foes="11000000" cont="0"/>
        <request index="2" response="00000000" foes="11000000" cont="0"/>
        <request index="3" response="00000000" foes="11000000" cont="0"/>
        <request index="4" response="00000000" foes="11000000" cont="0"/>
        <request index="5" response="00000000" foes="11000000" cont="0"/>
        <request index="6" response="00111111" foes="00111111" cont="0"/>
        <request index="7" response="00111111" foes="00111111" cont="0"/>
    </junction>
    <junction id="1480002" type="dead_end" x="280.83" y="142.33" incLanes="-1480000#0_0 -1480000#0_1 -1480000#0_2 -1480000#0_3" intLanes="" shape="280.83,142.33 281.05,129.73 280.83,142.33"/>
    <junction id="1480003" type="priority" x="93.60" y="139.13" incLanes="-1480001#1_0 -1480001#1_1 -1480001#1_2 -1480001#1_3 1480001#0_0 1480001#0_1 1480001#0_2 1480001#0_3 :1480003_w1_0 :1480003_w0_0" intLanes=":1480003_0_0 :1480003_0_1 :1480003_0_2 :1480003_3_0 :1480003_3_1 :1480003_3_2 :1480003_c0_0 :1480003_c1_0" shape="95.38,151.76 95.81,126.57 91.81,126.50 91.39,151.69">
        <request index="0" response="00000000" foes="11000000" cont="0"/>
        <request index="1" response="00000000" foes="11000000" cont="0"/>
        <request index="2" response="00000000" foes="11000000" cont="0"/>
        <request index="3" response="00000000" foes="11000000" cont="0"/>
        <request index="4" response="00000000" foes="11000000" cont="0"/>
        <request index="5" response="00000000" foes="11000000" cont="0"/>
        <request index="6" response="00111111" foes="00111111" cont="0"/>
        <request index="7" response="00111111" foes="00111111" cont="0"/>
    </junction>
    <junction id="1480004" type="dead_end" x="0.00" y="137.54" incLanes="-1480001#0_0 -1480001#0_1 -1480001#0_2 -1480001#0_3" intLanes="" shape="0.00,137.54 -0.21,150.14 0.00,137.54"/>
    <junction id="1480006" type="priority" x="139.17" y="213.22" incLanes="1480002#1_0 1480002#1_1 1480002#1_2 -1480002#2_0 -1480002#2_1 -1480002#2_2 :1480006_w1_0 :1480006_w0_0" intLanes=":1480006_0_0 :1480006_0_1 :1480006_2_0 :1480006_2_1 :1480006_c0_0 :1480006_c1_0" shape="148.60,211.38 129.81,211.06 129.74,215.06 148.53,215.38">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1480007" type="dead_end" x="138.03" y="279.87" incLanes="1480002#2_0 1480002#2_1 1480002#2_2" intLanes="" shape="138.03,279.87 147.43,280.03 138.03,279.87"/>
    <junction id="1480009" type="priority" x="141.69" y="65.48" incLanes="-1480003#2_0 -1480003#2_1 -1480003#2_2 1480003#1_0 1480003#1_1 1480003#1_2 :1480009_w1_0 :1480009_w0_0" intLanes=":1480009_0_0 :1480009_0_1 :1480009_2_0 :1480009_2_1 :1480009_c0_0 :1480009_c1_0" shape="151.12,63.64 132.33,63.32 132.26,67.32 151.05,67.64">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1480010" type="dead_end" x="142.81" y="0.00" incLanes="1480003#2_0 1480003#2_1 1480003#2_2" intLanes="" shape="142.81,0.00 133.41,-0.16 142.81,0.00"/>
    <junction id="cluster_1480000_1480005_1480008" type="traffic_light" x="140.42" y="139.94" incLanes="1480000#1_0 1480000#1_1 1480000#1_2 1480000#1_3 -1480003#1_0 -1480003#1_1 -1480003#1_2 1480001#1_0 1480001#1_1 1480001#1_2 1480001#1_3 -1480002#1_0 -1480002#1_1 -1480002#1_2 :cluster_1480000_1480005_1480008_w1_0 :cluster_1480000_1480005_1480008_w2_0 :cluster_1480000_1480005_1480008_w3_0 :cluster_1480000_1480005_1480008_w0_0" intLanes=":cluster_1480000_1480005_1480008_16_0 :cluster_1480000_1480005_1480008_1_0 :cluster_1480000_1480005_1480008_1_1 :cluster_1480000_1480005_1480008_17_0 :cluster_1480000_1480005_1480008_18_0 :cluster_1480000_1480005_1480008_5_0 :cluster_1480000_1480005_1480008_5_1 :cluster_1480000_1480005_1480008_19_0 :cluster_1480000_1480005_1480008_20_0 :cluster_1480000_1480005_1480008_9_0 :cluster_1480000_1480005_1480008_9_1 :cluster_1480000_1480005_1480008_21_0 :cluster_1480000_1480005_1480008_22_0 :cluster_1480000_1480005_1480008_13_0 :cluster_1480000_1480005_1480008_13_1 :cluster_1480000_1480005_1480008_23_0 :cluster_1480000_1480005_1480008_c0_0 :cluster_1480000_1480005_1480008_c1_0 :cluster_1480000_1480005_1480008_c2_0 :cluster_1480000_1480005_1480008_c3_0" shape="151.11,152.71 151.53,127.52 150.70,127.34 150.42,127.12 150.21,126.83 150.09,126.45 150.06,125.99 131.26,125.67 131.08,126.50 130.87,126.79 130.57,126.99 130.20,127.11 129.74,127.15 129.31,152.34 130.14,152.52 130.42,152.74 130.63,153.03 130.75,153.41 130.78,153.87 149.58,154.19 149.76,153.36 149.97,153.07 150.27,152.87 150.65,152.75">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100001100000" cont="0"/>
        <request index="2"  response="01011000000000000000" foes="01011111100001100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001000" foes="01100110111000001000" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01010110000011111000" cont="0"/>
        <request index="10" response="01010000000010000000" foes="01010110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000100001101110" foes="10010000100001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>

    <junction id=":cluster_1480000_1480005_1480008_16_0" type="internal" x="146.27" y="150.03" incLanes=":cluster_1480000_1480005_1480008_0_0" intLanes=":cluster_1480000_1480005_1480008_5_0 :cluster_1480000_1480005_1480008_5_1 :cluster_1480000_1480005_1480008_11_0 :cluster_1480000_1480005_1480008_c0_0 :cluster_1480000_1480005_1480008_c3_0"/>
    <junction id=":cluster_1480000_1480005_1480008_17_0" type="internal" x="142.25" y="137.83" incLanes=":cluster_1480000_1480005_1480008_3_0 1480001#1_1 1480001#1_2" intLanes=":cluster_1480000_1480005_1480008_5_0 :cluster_1480000_1480005_1480008_5_1 :cluster_1480000_1480005_1480008_7_0 :cluster_1480000_1480005_1480008_8_0 :cluster_1480000_1480005_1480008_9_0 :cluster_1480000_1480005_1480008_9_1 :cluster_1480000_1480005_1480008_13_0 :cluster_1480000_1480005_1480008_13_1 :cluster_1480000_1480005_1480008_15_0 :cluster_1480000_1480005_1480008_c0_0 :cluster_1480000_1480005_1480008_c1_0"/>
    <junction id=":cluster_1480000_1480005_1480008_18_0" type="internal" x="147.48" y="130.87" incLanes=":cluster_1480000_1480005_1480008_4_0" intLanes=":cluster_1480000_1480005_1480008_9_0 :cluster_1480000_1480005_1480008_9_1 :cluster_1480000_1480005_1480008_15_0 :cluster_1480000_1480005_1480008_c0_0 :cluster_1480000_1480005_1480008_c1_0"/>
    <junction id=":cluster_1480000_1480005_1480008_19_0" type="internal" x="141.45" y="132.06" incLanes=":cluster_1480000_1480005_1480008_7_0 -1480002#1_1 -1480002#1_2" intLanes=":cluster_1480000_1480005_1480008_1_0 :cluster_1480000_1480005_1480008_1_1 :cluster_1480000_1480005_1480008_3_0 :cluster_1480000_1480005_1480008_9_0 :cluster_1480000_1480005_1480008_9_1 :cluster_1480000_1480005_1480008_11_0 :cluster_1480000_1480005_1480008_12_0 :cluster_1480000_1480005_1480008_13_0 :cluster_1480000_1480005_1480008_13_1 :cluster_1480000_1480005_1480008_c1_0 :cluster_1480000_1480005_1480008_c2_0"/>
    <junction id=":cluster_1480000_1480005_1480008_20_0" type="internal" x="134.61" y="129.73" incLanes=":cluster_1480000_1480005_1480008_8_0" intLanes=":cluster_1480000_1480005_1480008_3_0 :cluster_1480000_1480005_1480008_13_0 :cluster_1480000_1480005_1480008_13_1 :cluster_1480000_1480005_1480008_c1_0 :cluster_1480000_1480005_1480008_c2_0"/>
    <junction id=":cluster_1480000_1480005_1480008_21_0" type="internal" x="138.62" y="142.02" incLanes=":cluster_1480000_1480005_1480008_11_0 1480000#1_1 1480000#1_2" intLanes=":cluster_1480000_1480005_1480008_0_0 :cluster_1480000_1480005_1480008_1_0 :cluster_1480000_1480005_1480008_1_1 :cluster_1480000_1480005_1480008_5_0 :cluster_1480000_1480005_1480008_5_1 :cluster_1480000_1480005_1480008_7_0 :cluster_1480000_1480005_1480008_13_0 :cluster_1480000_1480005_1480008_13_1 :cluster_1480000_1480005_1480008_15_0 :cluster_1480000_1480005_1480008_c2_0 :cluster_1480000_1480005_1480008_c3_0"/>
    <junction id=":cluster_1480000_1480005_1480008_22_0" type="internal" x="133.36" y="148.97" incLanes=":cluster_1480000_1480005_1480008_12_0" intLanes=":cluster_1480000_1480005_1480008_1_0 :cluster_1480000_1480005_1480008_1_1 :cluster_1480000_1480005_1480008_7_0 :cluster_1480000_1480005_1480008_c2_0 :cluster_1480000_1480005_1480008_c3_0"/>
    <junction id=":cluster_1480000_1480005_1480008_23_0" type="internal" x="139.39" y="147.74" incLanes=":cluster_1480000_1480005_1480008_15_0 -1480003#1_1 -1480003#1_2" intLanes=":cluster_1480000_1480005_1480008_1_0 :cluster_1480000_1480005_1480008_1_1 :cluster_1480000_1480005_1480008_3_0 :cluster_1480000_1480005_1480008_4_0 :cluster_1480000_1480005_1480008_5_0 :cluster_1480000_1480005_1480008_5_1 :cluster_1480000_1480005_1480008_9_0 :cluster_1480000_1480005_1480008_9_1 :cluster_1480000_1480005_1480008_11_0 :cluster_1480000_1480005_1480008_c0_0 :cluster_1480000_1480005_1480008_c3_0"/>

    <connection from="-1480000#1" to="-1480000#0" fromLane="1" toLane="1" via=":1480001_3_0" dir="s" state="M"/>
    <connection from="-1480000#1" to="-1480000#0" fromLane="2" toLane="2" via=":1480001_3_1" dir="s" state="M"/>
    <connection from="-1480000#1" to="-1480000#0" fromLane="3" toLane="3" via=":1480001_3_2" dir="s" state="M"/>
    <connection from="-1480001#1" to="-1480001#0" fromLane="1" toLane="1" via=":1480003_0_0" dir="s" state="M"/>
    <connection from="-1480001#1" to="-1480001#0" fromLane="2" toLane="2" via=":1480003_0_1" dir="s" state="M"/>
    <connection from="-1480001#1" to="-1480001#0" fromLane="3" toLane="3" via=":1480003_0_2" dir="s" state="M"/>
    <connection from="-1480002#1" to="-1480001#1" fromLane="1" toLane="1" via=":cluster_1480000_1480005_1480008_12_0" tl="cluster_1480000_1480005_1480008" linkIndex="12" dir="r" state="o"/>
    <connection from="-1480002#1" to="1480003#1" fromLane="1" toLane="1" via=":cluster_1480000_1480005_1480008_13_0" tl="cluster_1480000_1480005_1480008" linkIndex="13" dir="s" state="o"/>
    <connection from="-1480002#1" to="1480003#1" fromLane="2" toLane="2" via=":cluster_1480000_1480005_1480008_13_1" tl="cluster_1480000_1480005_1480008" linkIndex="14" dir="s" state="o"/>
    <connection from="-1480002#1" to="-1480000#1" fromLane="2" toLane="3" via=":cluster_1480000_1480005_1480008_15_0" tl="cluster_1480000_1480005_1480008" linkIndex="15" dir="l" state="o"/>
    <connection from="-1480002#2" to="-1480002#1" fromLane="1" toLane="1" via=":1480006_2_0" dir="s" state="M"/>
    <connection from="-1480002#2" to="-1480002#1" fromLane="2" toLane="2" via=":1480006_2_1" dir="s" state="M"/>
    <connection from="-1480003#1" to="-1480000#1" fromLane="1" toLane="1" via=":cluster_1480000_1480005_1480008_4_0" tl="cluster_1480000_1480005_1480008" linkIndex="4" dir="r" state="o"/>
    <connection from="-1480003#1" to="1480002#1" fromLane="1" toLane="1" via=":cluster_1480000_1480005_1480008_5_0" tl="cluster_1480000_1480005_1480008" linkIndex="5" dir="s" state="o"/>
    <connection from="-1480003#1" to="1480002#1" fromLane="2" toLane="2" via=":cluster_1480000_1480005_1480008_5_1" tl="cluster_1480000_1480005_1480008" linkIndex="6" dir="s" state="o"/>
    <connection from="-1480003#1" to="-1480001#1" fromLane="2" toLane="3" via=":cluster_1480000_1480005_1480008_7_0" tl="cluster_1480000_1480005_1480008" linkIndex="7" dir="l" state="o"/>
    <connection from="-1480003#2" to="-1480003#1" fromLane="1" toLane="1" via=":1480009_0_0" dir="s" state="M"/>
    <connection from="-1480003#2" to="-1480003#1" fromLane="2" toLane="2" via=":1480009_0_1" dir="s" state="M"/>
    <connection from="1480000#0" to="1480000#1" fromLane="1" toLane="1" via=":1480001_0_0" dir="s" state="M"/>
    <connection from="1480000#0" to="1480000#1" fromLane="2" toLane="2" via=":1480001_0_1" dir="s" state="M"/>
    <connection from="1480000#0" to="1480000#1" fromLane="3" toLane="3" via=":1480001_0_2" dir="s" state="M"/>
    <connection from="1480000#1" to="1480002#1" fromLane="1" toLane="1" via=":cluster_1480000_1480005_1480008_0_0" tl="cluster_1480000_1480005_1480008" linkIndex="0" dir="r" state="o"/>
    <connection from="1480000#1" to="-1480001#1" fromLane="1" toLane="1" via=":cluster_1480000_1480005_1480008_1_0" tl="cluster_1480000_1480005_1480008" linkIndex="1" dir="s" state="o"/>
    <connection from="1480000#1" to="-1480001#1" fromLane="2" toLane="2" via=":cluster_1480000_1480005_1480008_1_1" tl="cluster_1480000_1480005_1480008" linkIndex="2" dir="s" state="o"/>
    <connection from="1480000#1" to="1480003#1" fromLane="3" toLane="2" via=":cluster_1480000_1480005_1480008_3_0" tl="cluster_1480000_1480005_1480008" linkIndex="3" dir="l" state="o"/>
    <connection from="1480001#0" to="1480001#1" fromLane="1" toLane="1" via=":1480003_3_0" dir="s" state="M"/>
    <connection from="1480001#0" to="1480001#1" fromLane="2" toLane="2" via=":1480003_3_1" dir="s" state="M"/>
    <connection from="1480001#0" to="1480001#1" fromLane="3" toLane="3" via=":1480003_3_2" dir="s" state="M"/>
    <connection from="1480001#1" to="1480003#1" fromLane="1" toLane="1" via=":cluster_1480000_1480005_1480008_8_0" tl="cluster_1480000_1480005_1480008" linkIndex="8" dir="r" state="o"/>
    <connection from="1480001#1" to="-1480000#1" fromLane="1" toLane="1" via=":cluster_1480000_1480005_1480008_9_0" tl="cluster_1480000_1480005_1480008" linkIndex="9" dir="s" state="o"/>
    <connection from="1480001#1" to="-1480000#1" fromLane="2" toLane="2" via=":cluster_1480000_1480005_1480008_9_1" tl="cluster_1480000_1480005_1480008" linkIndex="10" dir="s" state="o"/>
    <connection from="1480001#1" to="1480002#1" fromLane="3" toLane="2" via=":cluster_1480000_1480005_1480008_11_0" tl="cluster_1480000_1480005_1480008" linkIndex="11" dir="l" state="o"/>
    <connection from="1480002#1" to="1480002#2" fromLane="1" toLane="1" via=":1480006_0_0" dir="s" state="M"/>
    <connection from="1480002#1" to="1480002#2" fromLane="2" toLane="2" via=":1480006_0_1" dir="s" state="M"/>
    <connection from="1480003#1" to="1480003#2" fromLane="1" toLane="1" via=":1480009_2_0" dir="s" state="M"/>
    <connection from="1480003#1" to="1480003#2" fromLane="2" toLane="2" via=":1480009_2_1" dir="s" state="M"/>

    <connection from=":1480001_0" to="1480000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1480001_0" to="1480000#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1480001_0" to="1480000#1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":1480001_3" to="-1480000#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1480001_3" to="-1480000#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1480001_3" to="-1480000#0" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":1480003_0" to="-1480001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1480003_0" to="-1480001#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1480003_0" to="-1480001#0" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":1480003_3" to="1480001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1480003_3" to="1480001#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1480003_3" to="1480001#1" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":1480006_0" to="1480002#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1480006_0" to="1480002#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1480006_2" to="-1480002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1480006_2" to="-1480002#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1480009_0" to="-1480003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1480009_0" to="-1480003#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1480009_2" to="1480003#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1480009_2" to="1480003#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_0" to="1480002#1" fromLane="0" toLane="1" via=":cluster_1480000_1480005_1480008_16_0" dir="r" state="m"/>
    <connection from=":cluster_1480000_1480005_1480008_16" to="1480002#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1480000_1480005_1480008_1" to="-1480001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_1" to="-1480001#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_3" to="1480003#1" fromLane="0" toLane="2" via=":cluster_1480000_1480005_1480008_17_0" dir="l" state="m"/>
    <connection from=":cluster_1480000_1480005_1480008_17" to="1480003#1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":cluster_1480000_1480005_1480008_4" to="-1480000#1" fromLane="0" toLane="1" via=":cluster_1480000_1480005_1480008_18_0" dir="r" state="m"/>
    <connection from=":cluster_1480000_1480005_1480008_18" to="-1480000#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1480000_1480005_1480008_5" to="1480002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_5" to="1480002#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_7" to="-1480001#1" fromLane="0" toLane="3" via=":cluster_1480000_1480005_1480008_19_0" dir="l" state="m"/>
    <connection from=":cluster_1480000_1480005_1480008_19" to="-1480001#1" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":cluster_1480000_1480005_1480008_8" to="1480003#1" fromLane="0" toLane="1" via=":cluster_1480000_1480005_1480008_20_0" dir="r" state="m"/>
    <connection from=":cluster_1480000_1480005_1480008_20" to="1480003#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1480000_1480005_1480008_9" to="-1480000#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_9" to="-1480000#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_11" to="1480002#1" fromLane="0" toLane="2" via=":cluster_1480000_1480005_1480008_21_0" dir="l" state="m"/>
    <connection from=":cluster_1480000_1480005_1480008_21" to="1480002#1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":cluster_1480000_1480005_1480008_12" to="-1480001#1" fromLane="0" toLane="1" via=":cluster_1480000_1480005_1480008_22_0" dir="r" state="m"/>
    <connection from=":cluster_1480000_1480005_1480008_22" to="-1480001#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1480000_1480005_1480008_13" to="1480003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_13" to="1480003#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_15" to="-1480000#1" fromLane="0" toLane="3" via=":cluster_1480000_1480005_1480008_23_0" dir="l" state="m"/>
    <connection from=":cluster_1480000_1480005_1480008_23" to="-1480000#1" fromLane="0" toLane="3" dir="l" state="m"/>

    <connection from=":1480001_c0" to=":1480001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480001_c1" to=":1480001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480001_w0" to=":1480001_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1480001_w0" to="1480000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1480000#0" to=":1480001_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480001_w1" to=":1480001_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1480001_w1" to="-1480000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1480000#1" to=":1480001_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480002_w0" to="1480000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1480000#0" to=":1480002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480003_c0" to=":1480003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480003_c1" to=":1480003_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480003_w0" to=":1480003_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1480003_w0" to="-1480001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1480001#1" to=":1480003_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480003_w1" to=":1480003_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1480003_w1" to="1480001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1480001#0" to=":1480003_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480004_w0" to="1480001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1480001#0" to=":1480004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480006_c0" to=":1480006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480006_c1" to=":1480006_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480006_w0" to=":1480006_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1480006_w0" to="1480002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1480002#1" to=":1480006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480006_w1" to=":1480006_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1480006_w1" to="-1480002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1480002#2" to=":1480006_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480007_w0" to="-1480002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1480002#2" to=":1480007_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480009_c0" to=":1480009_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480009_c1" to=":1480009_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480009_w0" to=":1480009_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1480009_w0" to="-1480003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1480003#2" to=":1480009_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480009_w1" to=":1480009_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1480009_w1" to="1480003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1480003#1" to=":1480009_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1480010_w0" to="-1480003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1480003#2" to=":1480010_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_c0" to=":cluster_1480000_1480005_1480008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_c1" to=":cluster_1480000_1480005_1480008_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_c2" to=":cluster_1480000_1480005_1480008_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_c3" to=":cluster_1480000_1480005_1480008_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_w0" to=":cluster_1480000_1480005_1480008_c3" fromLane="0" toLane="0" tl="cluster_1480000_1480005_1480008" linkIndex="19" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_w0" to="1480002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1480000#1" to=":cluster_1480000_1480005_1480008_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_w1" to=":cluster_1480000_1480005_1480008_c0" fromLane="0" toLane="0" tl="cluster_1480000_1480005_1480008" linkIndex="16" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_w1" to="-1480000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1480003#1" to=":cluster_1480000_1480005_1480008_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_w2" to=":cluster_1480000_1480005_1480008_c1" fromLane="0" toLane="0" tl="cluster_1480000_1480005_1480008" linkIndex="17" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_w2" to="1480003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1480001#1" to=":cluster_1480000_1480005_1480008_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_w3" to=":cluster_1480000_1480005_1480008_c2" fromLane="0" toLane="0" tl="cluster_1480000_1480005_1480008" linkIndex="18" dir="s" state="M"/>
    <connection from=":cluster_1480000_1480005_1480008_w3" to="-1480001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1480002#1" to=":cluster_1480000_1480005_1480008_w3" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
