<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_roundabout_09, osm/parma.osm cropped to bbox 10.2994250,44.7955330,10.3032290,44.7982330, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-602783.96,-4961071.61" convBoundary="0.00,0.00,282.75,279.88" origBoundary="10.299552,44.795623,10.303102,44.798143" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1330000_0" function="internal">
        <lane id=":1330000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.59" length="7.13" shape="175.53,144.44 174.66,144.79 173.75,145.88 172.82,147.70 171.86,150.25"/>
        <lane id=":1330000_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.28" length="11.72" shape="175.59,141.24 173.62,141.76 171.81,143.36 170.14,146.07 168.62,149.86"/>
    </edge>
    <edge id=":1330000_2" function="internal">
        <lane id=":1330000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.59" length="7.13" shape="172.21,128.92 173.08,131.50 173.95,133.35 174.82,134.46 175.69,134.84"/>
        <lane id=":1330000_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.63" length="9.81" shape="172.21,128.92 172.72,130.75 173.66,133.84 174.72,136.75 175.64,138.04"/>
    </edge>
    <edge id=":1330000_4" function="internal">
        <lane id=":1330000_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.54" shape="172.21,128.92 173.80,134.96 174.29,139.62 173.65,144.26 171.86,150.25"/>
        <lane id=":1330000_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.54" shape="168.95,129.20 170.55,135.14 171.04,139.57 170.40,143.98 168.62,149.86"/>
    </edge>
    <edge id=":1330000_c0" function="crossing" crossingEdges="1330001#0 -1330001#0">
        <lane id=":1330000_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="173.72,133.21 173.51,146.01" outlineShape="175.72,133.24 175.51,146.04 175.51,146.14 175.51,146.04 175.02,146.32 174.58,147.05 174.19,148.04 173.96,148.76 171.51,145.98 171.72,133.18 174.26,130.47 174.46,131.21 174.83,132.21 175.25,132.95"/>
    </edge>
    <edge id=":1330000_w0" function="walkingarea">
        <lane id=":1330000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="175.46,149.04 175.51,146.04 175.02,146.32 174.58,147.05 174.19,148.04 173.85,149.11 173.58,150.07"/>
    </edge>
    <edge id=":1330000_w1" function="walkingarea">
        <lane id=":1330000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="175.72,133.24 175.77,130.24 173.92,129.15 174.16,130.13 174.46,131.21 174.83,132.21 175.25,132.95"/>
    </edge>
    <edge id=":1330006_0" function="internal">
        <lane id=":1330006_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.61" length="7.17" shape="148.89,172.04 148.24,171.32 146.90,170.83 144.87,170.58 142.15,170.57"/>
        <lane id=":1330006_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.30" length="11.75" shape="151.90,170.97 150.73,169.29 148.58,168.13 145.47,167.50 141.39,167.39"/>
    </edge>
    <edge id=":1330006_2" function="internal">
        <lane id=":1330006_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.58" length="7.13" shape="162.27,163.50 160.16,165.21 158.73,166.67 157.99,167.88 157.93,168.83"/>
        <lane id=":1330006_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.61" length="9.82" shape="162.27,163.50 160.74,164.62 158.17,166.57 155.81,168.59 154.92,169.90"/>
    </edge>
    <edge id=":1330006_4" function="internal">
        <lane id=":1330006_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="162.27,163.50 157.16,167.08 152.96,169.15 148.38,170.16 142.15,170.57"/>
        <lane id=":1330006_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="160.89,160.54 155.86,164.09 151.88,166.08 147.52,167.02 141.39,167.39"/>
    </edge>
    <edge id=":1330006_c0" function="crossing" crossingEdges="1330002#0 -1330002#0">
        <lane id=":1330006_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="158.77,166.41 146.71,170.69" outlineShape="159.44,168.29 147.38,172.58 147.29,172.61 147.38,172.58 146.95,172.22 146.11,172.04 145.04,172.01 144.25,172.04 146.04,168.81 158.10,164.52 161.52,165.97 160.91,166.41 160.10,167.10 159.55,167.75"/>
    </edge>
    <edge id=":1330006_w0" function="walkingarea">
        <lane id=":1330006_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="144.55,173.58 147.38,172.58 146.95,172.22 146.11,172.04 145.04,172.01 143.92,172.05 142.91,172.12"/>
    </edge>
    <edge id=":1330006_w1" function="walkingarea">
        <lane id=":1330006_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="159.44,168.29 162.27,167.29 162.65,165.18 161.82,165.75 160.91,166.41 160.10,167.10 159.55,167.75"/>
    </edge>
    <edge id=":1330012_0" function="internal">
        <lane id=":1330012_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.61" length="7.15" shape="126.32,166.21 123.98,164.83 122.10,164.00 120.71,163.73 119.79,164.02"/>
        <lane id=":1330012_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.64" length="9.82" shape="126.32,166.21 124.74,165.16 122.01,163.44 119.29,161.93 117.75,161.55"/>
    </edge>
    <edge id=":1330012_2" function="internal">
        <lane id=":1330012_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="126.32,166.21 121.17,162.67 117.77,159.46 115.22,155.53 112.67,149.83"/>
        <lane id=":1330012_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="128.60,163.87 123.52,160.41 120.26,157.38 117.86,153.63 115.37,148.01"/>
    </edge>
    <edge id=":1330012_4" function="internal">
        <lane id=":1330012_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.58" length="7.13" shape="113.66,156.63 114.10,155.78 114.08,154.37 113.61,152.39 112.67,149.83"/>
        <lane id=":1330012_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.27" length="11.73" shape="115.71,159.09 116.87,157.42 117.20,155.01 116.70,151.87 115.37,148.01"/>
    </edge>
    <edge id=":1330012_c0" function="crossing" crossingEdges="1330003#0 -1330003#0">
        <lane id=":1330012_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="122.35,163.97 114.18,154.12" outlineShape="120.81,165.25 112.64,155.39 112.58,155.32 112.64,155.39 112.83,154.87 112.69,154.03 112.35,153.02 112.05,152.33 115.72,152.84 123.89,162.69 123.76,166.39 123.11,165.96 122.17,165.44 121.37,165.16"/>
    </edge>
    <edge id=":1330012_w0" function="walkingarea">
        <lane id=":1330012_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="110.73,153.09 112.64,155.39 112.83,154.87 112.69,154.03 112.35,153.02 111.90,151.99 111.48,151.08"/>
    </edge>
    <edge id=":1330012_w1" function="walkingarea">
        <lane id=":1330012_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="120.81,165.25 122.73,167.56 124.87,167.15 124.05,166.57 123.11,165.96 122.17,165.44 121.37,165.16"/>
    </edge>
    <edge id=":1330019_0" function="internal">
        <lane id=":1330019_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.60" length="7.15" shape="120.60,113.49 121.51,113.81 122.91,113.58 124.80,112.81 127.19,111.50"/>
        <lane id=":1330019_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.29" length="11.73" shape="118.48,115.89 120.32,116.79 122.75,116.76 125.77,115.80 129.39,113.91"/>
    </edge>
    <edge id=":1330019_2" function="internal">
        <lane id=":1330019_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.59" length="7.13" shape="113.03,127.44 114.05,124.92 114.59,122.95 114.65,121.54 114.24,120.68"/>
        <lane id=":1330019_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.62" length="9.81" shape="113.03,127.44 113.83,125.72 115.13,122.77 116.21,119.87 116.36,118.28"/>
    </edge>
    <edge id=":1330019_4" function="internal">
        <lane id=":1330019_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="113.03,127.44 115.76,121.83 118.43,117.98 121.93,114.88 127.19,111.50"/>
        <lane id=":1330019_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.53" shape="115.68,129.35 118.34,123.81 120.85,120.14 124.21,117.21 129.39,113.91"/>
    </edge>
    <edge id=":1330019_c0" function="crossing" crossingEdges="1330004#0 -1330004#0">
        <lane id=":1330019_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="114.68,123.21 123.16,113.62" outlineShape="113.18,121.88 121.66,112.29 121.72,112.22 121.66,112.29 122.21,112.40 123.02,112.14 123.97,111.65 124.64,111.25 124.65,114.94 116.17,124.53 112.49,124.93 112.81,124.24 113.18,123.24 113.35,122.41"/>
    </edge>
    <edge id=":1330019_w0" function="walkingarea">
        <lane id=":1330019_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="123.65,110.05 121.66,112.29 122.21,112.40 123.02,112.14 123.97,111.65 124.93,111.07 125.77,110.51"/>
    </edge>
    <edge id=":1330019_w1" function="walkingarea">
        <lane id=":1330019_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="113.18,121.88 111.19,124.13 111.88,126.16 112.33,125.26 112.81,124.24 113.18,123.24 113.35,122.41"/>
    </edge>
    <edge id=":1330025_0" function="internal">
        <lane id=":1330025_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.57" length="7.13" shape="158.87,109.90 158.89,110.85 159.60,112.08 160.98,113.59 163.04,115.36"/>
        <lane id=":1330025_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.26" length="11.73" shape="155.90,108.73 155.69,110.77 156.56,113.03 158.51,115.53 161.55,118.27"/>
    </edge>
    <edge id=":1330025_2" function="internal">
        <lane id=":1330025_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.61" length="7.16" shape="143.15,107.66 145.88,107.73 147.91,107.55 149.27,107.10 149.94,106.40"/>
        <lane id=":1330025_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.64" length="9.83" shape="143.15,107.66 145.05,107.80 148.27,107.99 151.38,107.98 152.92,107.57"/>
    </edge>
    <edge id=":1330025_4" function="internal">
        <lane id=":1330025_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.52" shape="143.15,107.66 149.37,108.26 153.90,109.42 158.04,111.62 163.04,115.36"/>
        <lane id=":1330025_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.52" shape="142.30,110.81 148.41,111.38 152.73,112.45 156.64,114.57 161.55,118.27"/>
    </edge>
    <edge id=":1330025_c0" function="crossing" crossingEdges="1330005#0 -1330005#0">
        <lane id=":1330025_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="147.72,107.68 159.64,112.35" outlineShape="148.45,105.81 160.36,110.48 160.46,110.52 160.36,110.48 160.46,111.03 160.98,111.70 161.77,112.41 162.37,112.88 158.91,114.21 146.99,109.54 145.30,106.26 146.09,106.31 147.16,106.31 148.01,106.16"/>
    </edge>
    <edge id=":1330025_w0" function="walkingarea">
        <lane id=":1330025_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="163.16,111.58 160.36,110.48 160.46,111.03 160.98,111.70 161.77,112.41 162.66,113.10 163.47,113.69"/>
    </edge>
    <edge id=":1330025_w1" function="walkingarea">
        <lane id=":1330025_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="148.45,105.81 145.65,104.72 143.97,106.13 144.97,106.23 146.09,106.31 147.16,106.31 148.01,106.16"/>
    </edge>
    <edge id=":1330032_0" function="internal">
        <lane id=":1330032_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="188.39,144.65 184.39,144.59"/>
        <lane id=":1330032_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="188.44,141.45 184.44,141.39"/>
    </edge>
    <edge id=":1330032_2" function="internal">
        <lane id=":1330032_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="184.55,134.99 188.55,135.05"/>
        <lane id=":1330032_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="184.50,138.19 188.50,138.25"/>
    </edge>
    <edge id=":1330032_c0" function="crossing" crossingEdges="1330001#1 -1330001#1">
        <lane id=":1330032_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="186.57,133.42 186.37,146.22" outlineShape="188.57,133.45 188.37,146.25 184.37,146.19 184.32,149.19 188.32,149.25 188.37,146.25 184.37,146.19 184.57,133.39 184.61,131.39 184.57,133.39"/>
    </edge>
    <edge id=":1330032_c1" function="crossing" crossingEdges="-1330001#0 1330001#0">
        <lane id=":1330032_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="186.37,146.22 186.57,133.42" outlineShape="184.37,146.19 184.57,133.39 188.60,131.45 188.62,130.45 184.62,130.39 184.57,133.39 188.57,133.45 184.57,133.39 188.57,133.45 188.37,146.25 184.37,146.19 184.32,149.19 188.32,149.25 188.37,146.25"/>
    </edge>
    <edge id=":1330032_w0" function="walkingarea">
        <lane id=":1330032_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="188.37,146.25 184.37,146.19 184.32,149.19 188.32,149.25 188.37,146.25 184.37,146.19"/>
    </edge>
    <edge id=":1330032_w1" function="walkingarea">
        <lane id=":1330032_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="184.57,133.39 188.57,133.45 188.62,130.45 184.62,130.39 184.57,133.39 188.57,133.45"/>
    </edge>
    <edge id=":1330033_0" function="internal">
        <lane id=":1330033_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="242.09,145.51 238.09,145.45"/>
        <lane id=":1330033_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="242.14,142.31 238.14,142.25"/>
    </edge>
    <edge id=":1330033_2" function="internal">
        <lane id=":1330033_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="238.25,135.85 242.25,135.91"/>
        <lane id=":1330033_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="238.20,139.05 242.20,139.11"/>
    </edge>
    <edge id=":1330033_c0" function="crossing" crossingEdges="1330001#2 -1330001#2">
        <lane id=":1330033_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="240.27,134.28 240.07,147.08" outlineShape="242.27,134.31 242.07,147.11 238.07,147.05 238.02,150.05 242.02,150.11 242.07,147.21 238.07,147.05 238.27,134.25 238.30,132.25 238.27,134.25"/>
    </edge>
    <edge id=":1330033_c1" function="crossing" crossingEdges="-1330001#1 1330001#1">
        <lane id=":1330033_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="240.07,147.08 240.27,134.28" outlineShape="238.07,147.05 238.27,134.25 242.27,134.21 242.32,131.31 238.32,131.25 238.27,134.25 242.27,134.31 238.27,134.25 242.27,134.31 242.07,147.11 238.07,147.05 238.07,147.15"/>
    </edge>
    <edge id=":1330033_w0" function="walkingarea">
        <lane id=":1330033_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="242.07,147.11 238.07,147.05 238.02,150.05 242.02,150.11 242.07,147.11 238.07,147.05"/>
    </edge>
    <edge id=":1330033_w1" function="walkingarea">
        <lane id=":1330033_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="238.27,134.25 242.27,134.31 242.32,131.31 238.32,131.25 238.27,134.25 242.27,134.31"/>
    </edge>
    <edge id=":1330034_w0" function="walkingarea">
        <lane id=":1330034_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="282.65,147.76 282.60,150.76 282.90,131.96 282.85,134.96"/>
    </edge>
    <edge id=":1330036_0" function="internal">
        <lane id=":1330036_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="153.14,184.08 151.81,180.30"/>
        <lane id=":1330036_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="156.16,183.01 154.83,179.24"/>
    </edge>
    <edge id=":1330036_2" function="internal">
        <lane id=":1330036_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="160.86,177.11 162.19,180.88"/>
        <lane id=":1330036_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="157.84,178.17 159.18,181.94"/>
    </edge>
    <edge id=":1330036_c0" function="crossing" crossingEdges="1330002#1 -1330002#1">
        <lane id=":1330036_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="163.03,178.46 150.97,182.72" outlineShape="163.70,180.34 151.63,184.61 150.30,180.84 147.47,181.83 148.80,185.61 151.54,184.64 150.30,180.84 162.37,176.57 162.46,176.54"/>
    </edge>
    <edge id=":1330036_c1" function="crossing" crossingEdges="-1330002#0 1330002#0">
        <lane id=":1330036_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="150.96,182.72 163.04,178.46" outlineShape="150.30,180.83 162.37,176.58 163.70,180.35 162.37,176.57 163.70,180.35 151.63,184.60"/>
    </edge>
    <edge id=":1330036_w0" function="walkingarea">
        <lane id=":1330036_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="151.63,184.61 150.30,180.83 147.47,181.83 148.80,185.61 151.63,184.61 150.30,180.84"/>
    </edge>
    <edge id=":1330036_w1" function="walkingarea">
        <lane id=":1330036_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="162.37,176.57 163.70,180.34 166.53,179.34 165.20,175.58 162.37,176.57 163.70,180.35"/>
    </edge>
    <edge id=":1330037_0" function="internal">
        <lane id=":1330037_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="170.75,233.88 169.42,230.10"/>
        <lane id=":1330037_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="173.77,232.81 172.43,229.04"/>
    </edge>
    <edge id=":1330037_2" function="internal">
        <lane id=":1330037_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="178.47,226.90 179.80,230.68"/>
        <lane id=":1330037_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="175.45,227.97 176.78,231.74"/>
    </edge>
    <edge id=":1330037_c0" function="crossing" crossingEdges="1330002#2 -1330002#2">
        <lane id=":1330037_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="180.64,228.26 168.58,232.52" outlineShape="181.40,230.11 169.24,234.41 167.91,230.64 169.24,234.41 167.91,230.64 179.98,226.37"/>
    </edge>
    <edge id=":1330037_c1" function="crossing" crossingEdges="-1330002#1 1330002#1">
        <lane id=":1330037_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="168.58,232.52 180.64,228.26" outlineShape="167.91,230.64 179.98,226.37 181.31,230.14 184.14,229.14 182.81,225.37 180.07,226.34 181.31,230.14 169.24,234.41 167.36,235.07 169.24,234.41"/>
    </edge>
    <edge id=":1330037_w0" function="walkingarea">
        <lane id=":1330037_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="169.24,234.41 167.91,230.64 165.08,231.64 166.41,235.41 169.24,234.41 167.91,230.64"/>
    </edge>
    <edge id=":1330037_w1" function="walkingarea">
        <lane id=":1330037_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="179.98,226.37 181.31,230.14 184.14,229.14 182.81,225.37 179.98,226.37 181.31,230.14"/>
    </edge>
    <edge id=":1330038_w0" function="walkingarea">
        <lane id=":1330038_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="186.07,282.01 183.24,283.01 200.96,276.75 198.13,277.75"/>
    </edge>
    <edge id=":1330040_0" function="internal">
        <lane id=":1330040_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="113.00,169.64 109.92,172.19"/>
        <lane id=":1330040_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="110.96,167.18 107.88,169.73"/>
    </edge>
    <edge id=":1330040_2" function="internal">
        <lane id=":1330040_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="103.80,164.80 106.88,162.25"/>
        <lane id=":1330040_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="105.84,167.26 108.92,164.71"/>
    </edge>
    <edge id=":1330040_c0" function="crossing" crossingEdges="-1330003#0 1330003#0">
        <lane id=":1330040_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="104.32,162.29 112.48,172.15" outlineShape="105.86,161.02 114.02,170.87 110.94,173.42 112.86,175.74 115.94,173.18 114.09,170.95 110.94,173.42 102.78,163.57 105.86,161.02 103.94,158.70 100.86,161.26 102.78,163.57"/>
    </edge>
    <edge id=":1330040_c1" function="crossing" crossingEdges="1330003#1 -1330003#1">
        <lane id=":1330040_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="112.48,172.15 104.32,162.29" outlineShape="110.94,173.42 102.78,163.57 105.79,160.94 103.94,158.70 100.86,161.26 102.78,163.57 105.86,161.02 102.78,163.57 105.86,161.02 114.02,170.87"/>
    </edge>
    <edge id=":1330040_w0" function="walkingarea">
        <lane id=":1330040_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="114.02,170.87 110.94,173.42 112.86,175.74 115.94,173.18 114.02,170.87 110.94,173.42"/>
    </edge>
    <edge id=":1330040_w1" function="walkingarea">
        <lane id=":1330040_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="102.78,163.57 105.86,161.02 103.94,158.70 100.86,161.26 102.78,163.57 105.86,161.02"/>
    </edge>
    <edge id=":1330041_0" function="internal">
        <lane id=":1330041_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="36.94,232.63 33.86,235.18"/>
        <lane id=":1330041_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="34.90,230.17 31.82,232.72"/>
    </edge>
    <edge id=":1330041_2" function="internal">
        <lane id=":1330041_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="27.74,227.79 30.82,225.24"/>
        <lane id=":1330041_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="29.78,230.25 32.86,227.70"/>
    </edge>
    <edge id=":1330041_c0" function="crossing" crossingEdges="-1330003#1 1330003#1">
        <lane id=":1330041_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="28.26,225.28 36.42,235.14" outlineShape="29.80,224.01 37.96,233.86 34.88,236.41 36.79,238.73 39.88,236.17 38.03,233.94 34.88,236.41 26.72,226.56 26.65,226.48"/>
    </edge>
    <edge id=":1330041_c1" function="crossing" crossingEdges="1330003#2 -1330003#2">
        <lane id=":1330041_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="36.42,235.14 28.26,225.28" outlineShape="34.95,236.49 26.72,226.56 28.52,222.46 27.88,221.69 24.80,224.25 26.72,226.56 29.80,224.01 26.72,226.56 29.80,224.01 37.96,233.86 34.88,236.41 36.79,238.73 39.88,236.17 37.96,233.86"/>
    </edge>
    <edge id=":1330041_w0" function="walkingarea">
        <lane id=":1330041_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="37.96,233.86 34.88,236.41 36.79,238.73 39.88,236.17 37.96,233.86 34.88,236.41"/>
    </edge>
    <edge id=":1330041_w1" function="walkingarea">
        <lane id=":1330041_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="26.72,226.56 29.80,224.01 27.88,221.69 24.80,224.25 26.72,226.56 29.80,224.01"/>
    </edge>
    <edge id=":1330042_w0" function="walkingarea">
        <lane id=":1330042_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="-4.08,252.06 -6.00,249.75 6.00,264.23 4.08,261.92"/>
    </edge>
    <edge id=":1330044_0" function="internal">
        <lane id=":1330044_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="107.64,114.85 104.63,112.20"/>
        <lane id=":1330044_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="109.75,112.45 106.75,109.80"/>
    </edge>
    <edge id=":1330044_2" function="internal">
        <lane id=":1330044_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="110.99,105.01 113.98,107.65"/>
        <lane id=":1330044_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="108.87,107.41 111.87,110.05"/>
    </edge>
    <edge id=":1330044_c0" function="crossing" crossingEdges="-1330004#0 1330004#0">
        <lane id=":1330044_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="113.54,105.13 105.08,114.73" outlineShape="115.04,106.45 106.58,116.05 103.58,113.41 101.59,115.65 104.59,118.30 106.51,116.13 103.58,113.41 112.04,103.81 115.04,106.45 117.03,104.20 114.04,101.56 112.05,103.81"/>
    </edge>
    <edge id=":1330044_c1" function="crossing" crossingEdges="1330004#1 -1330004#1">
        <lane id=":1330044_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="105.07,114.73 113.55,105.13" outlineShape="103.57,113.40 112.05,103.81 115.05,106.46 112.04,103.81 115.05,106.46 106.57,116.05 103.57,113.40 103.51,113.48"/>
    </edge>
    <edge id=":1330044_w0" function="walkingarea">
        <lane id=":1330044_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="106.57,116.05 103.57,113.40 101.59,115.65 104.59,118.30 106.58,116.05 103.58,113.41"/>
    </edge>
    <edge id=":1330044_w1" function="walkingarea">
        <lane id=":1330044_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="112.04,103.81 115.04,106.45 117.03,104.20 114.04,101.56 112.05,103.81 115.05,106.46"/>
    </edge>
    <edge id=":1330045_0" function="internal">
        <lane id=":1330045_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="79.71,90.18 76.71,87.53"/>
        <lane id=":1330045_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="81.83,87.78 78.83,85.13"/>
    </edge>
    <edge id=":1330045_2" function="internal">
        <lane id=":1330045_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="83.07,80.34 86.07,82.99"/>
        <lane id=":1330045_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="80.95,82.74 83.95,85.39"/>
    </edge>
    <edge id=":1330045_c0" function="crossing" crossingEdges="-1330004#1 1330004#1">
        <lane id=":1330045_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="85.63,80.46 77.15,90.06" outlineShape="87.13,81.79 78.65,91.38 75.65,88.73 73.67,90.98 76.66,93.63 78.65,91.38 75.65,88.73 84.13,79.14 87.13,81.79 89.11,79.54 86.12,76.89 84.13,79.14"/>
    </edge>
    <edge id=":1330045_c1" function="crossing" crossingEdges="1330004#2 -1330004#2">
        <lane id=":1330045_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="77.15,90.06 85.63,80.46" outlineShape="75.65,88.73 84.13,79.14 87.13,81.79 84.13,79.14 87.13,81.79 78.65,91.38 75.65,88.73 73.67,90.98 76.66,93.63 78.65,91.38"/>
    </edge>
    <edge id=":1330045_w0" function="walkingarea">
        <lane id=":1330045_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="78.65,91.38 75.65,88.73 73.67,90.98 76.66,93.63 78.65,91.38 75.65,88.73"/>
    </edge>
    <edge id=":1330045_w1" function="walkingarea">
        <lane id=":1330045_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="84.13,79.14 87.13,81.79 89.11,79.54 86.12,76.89 84.13,79.14 87.13,81.79"/>
    </edge>
    <edge id=":1330046_w0" function="walkingarea">
        <lane id=":1330046_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="8.08,11.93 10.06,9.69 -2.38,23.77 -0.40,21.53"/>
    </edge>
    <edge id=":1330048_0" function="internal">
        <lane id=":1330048_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="163.52,97.99 162.07,101.71"/>
        <lane id=":1330048_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="160.54,96.83 159.09,100.55"/>
    </edge>
    <edge id=":1330048_2" function="internal">
        <lane id=":1330048_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="153.12,98.23 154.57,94.50"/>
        <lane id=":1330048_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="156.10,99.39 157.56,95.67"/>
    </edge>
    <edge id=":1330048_c0" function="crossing" crossingEdges="1330005#1 -1330005#1">
        <lane id=":1330048_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="152.36,95.78 164.28,100.44" outlineShape="153.08,93.92 165.01,98.57 163.56,102.30 165.01,98.57 163.56,102.30 151.63,97.65"/>
    </edge>
    <edge id=":1330048_c1" function="crossing" crossingEdges="-1330005#0 1330005#0">
        <lane id=":1330048_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="164.28,100.43 152.36,95.79" outlineShape="163.56,102.30 151.63,97.65 153.08,93.93 150.29,92.83 148.83,96.56 151.54,97.62 153.08,93.93 165.01,98.57 163.56,102.30 166.35,103.38 167.80,99.66 165.01,98.57"/>
    </edge>
    <edge id=":1330048_w0" function="walkingarea">
        <lane id=":1330048_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="165.01,98.57 163.56,102.30 166.35,103.38 167.80,99.66 165.01,98.57 163.56,102.30"/>
    </edge>
    <edge id=":1330048_w1" function="walkingarea">
        <lane id=":1330048_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.34" width="4.00" shape="151.63,97.65 153.08,93.92 150.29,92.83 148.83,96.56 151.63,97.65 153.08,93.92"/>
    </edge>
    <edge id=":1330049_0" function="internal">
        <lane id=":1330049_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="189.19,32.18 187.74,35.91"/>
        <lane id=":1330049_0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="186.21,31.02 184.75,34.74"/>
    </edge>
    <edge id=":1330049_2" function="internal">
        <lane id=":1330049_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="178.79,32.42 180.24,28.69"/>
        <lane id=":1330049_2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="181.77,33.58 183.23,29.86"/>
    </edge>
    <edge id=":1330049_c0" function="crossing" crossingEdges="1330005#2 -1330005#2">
        <lane id=":1330049_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="178.03,29.98 189.95,34.62" outlineShape="178.75,28.11 190.68,32.76 189.23,36.49 192.02,37.58 193.47,33.85 190.77,32.80 189.23,36.49 177.30,31.84 175.44,31.11 177.30,31.84"/>
    </edge>
    <edge id=":1330049_c1" function="crossing" crossingEdges="-1330005#1 1330005#1">
        <lane id=":1330049_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="189.95,34.63 178.03,29.97" outlineShape="189.23,36.49 177.30,31.84 178.75,28.11 177.30,31.84 178.75,28.11 190.68,32.76 189.23,36.49 192.02,37.58 193.47,33.85 190.68,32.76"/>
    </edge>
    <edge id=":1330049_w0" function="walkingarea">
        <lane id=":1330049_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="190.68,32.76 189.23,36.49 192.02,37.58 193.47,33.85 190.68,32.76 189.23,36.49"/>
    </edge>
    <edge id=":1330049_w1" function="walkingarea">
        <lane id=":1330049_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="177.30,31.84 178.75,28.11 175.96,27.02 174.51,30.75 177.30,31.84 178.75,28.11"/>
    </edge>
    <edge id=":1330050_w0" function="walkingarea">
        <lane id=":1330050_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.80" width="3.00" shape="202.54,2.32 205.34,3.41 187.82,-3.41 190.62,-2.32"/>
    </edge>

    <edge id="-1330001#0" from="1330032" to="1330000" name="Via roundabout 09 2" priority="11" type="highway.secondary" shape="186.47,139.82 178.44,139.69 172.42,139.59">
        <lane id="-1330001#0_0" index="0" allow="pedestrian" speed="13.89" length="8.86" width="3.00" shape="184.34,147.69 178.31,147.59 175.48,147.54"/>
        <lane id="-1330001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.86" shape="184.39,144.59 178.36,144.49 175.53,144.44"/>
        <lane id="-1330001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.86" shape="184.44,141.39 178.41,141.29 175.59,141.24"/>
    </edge>
    <edge id="-1330001#1" from="1330033" to="1330032" name="Via roundabout 09 2" priority="11" type="highway.secondary">
        <lane id="-1330001#1_0" index="0" allow="pedestrian" speed="13.89" length="49.71" width="3.00" shape="238.04,148.55 188.34,147.75"/>
        <lane id="-1330001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="49.71" shape="238.09,145.45 188.39,144.65"/>
        <lane id="-1330001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="49.71" shape="238.14,142.25 188.44,141.45"/>
    </edge>
    <edge id="-1330001#2" from="1330034" to="1330033" name="Via roundabout 09 2" priority="11" type="highway.secondary">
        <lane id="-1330001#2_0" index="0" allow="pedestrian" speed="13.89" length="40.59" width="3.00" shape="282.62,149.26 242.04,148.61"/>
        <lane id="-1330001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="40.59" shape="282.67,146.16 242.09,145.51"/>
        <lane id="-1330001#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="40.59" shape="282.72,142.96 242.14,142.31"/>
    </edge>
    <edge id="-1330002#0" from="1330036" to="1330006" name="Via roundabout 09 3" priority="11" type="highway.secondary" shape="157.00,180.59 154.34,173.05 152.33,167.39">
        <lane id="-1330002#0_0" index="0" allow="pedestrian" speed="13.89" length="8.76" width="3.00" shape="148.88,181.33 146.89,175.68 145.97,173.08"/>
        <lane id="-1330002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.76" shape="151.81,180.30 149.81,174.65 148.89,172.04"/>
        <lane id="-1330002#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.76" shape="154.83,179.24 152.83,173.58 151.90,170.97"/>
    </edge>
    <edge id="-1330002#1" from="1330037" to="1330036" name="Via roundabout 09 3" priority="11" type="highway.secondary">
        <lane id="-1330002#1_0" index="0" allow="pedestrian" speed="13.89" length="48.82" width="3.00" shape="166.50,231.14 150.22,185.11"/>
        <lane id="-1330002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="48.82" shape="169.42,230.10 153.14,184.08"/>
        <lane id="-1330002#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="48.82" shape="172.43,229.04 156.16,183.01"/>
    </edge>
    <edge id="-1330002#2" from="1330038" to="1330037" name="Via roundabout 09 3" priority="11" type="highway.secondary">
        <lane id="-1330002#2_0" index="0" allow="pedestrian" speed="13.89" length="50.49" width="3.00" shape="184.65,282.51 167.83,234.91"/>
        <lane id="-1330002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.49" shape="187.57,281.48 170.75,233.88"/>
        <lane id="-1330002#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.49" shape="190.59,280.41 173.77,232.81"/>
    </edge>
    <edge id="-1330003#0" from="1330040" to="1330012" name="Via roundabout 09 4" priority="11" type="highway.secondary" shape="108.40,167.22 114.57,162.11 119.20,158.27">
        <lane id="-1330003#0_0" index="0" allow="pedestrian" speed="13.89" length="8.81" width="3.00" shape="104.90,159.86 109.53,156.03 111.68,154.24"/>
        <lane id="-1330003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.81" shape="106.88,162.25 111.51,158.41 113.66,156.63"/>
        <lane id="-1330003#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.81" shape="108.92,164.71 113.55,160.88 115.71,159.09"/>
    </edge>
    <edge id="-1330003#1" from="1330041" to="1330040" name="Via roundabout 09 4" priority="11" type="highway.secondary">
        <lane id="-1330003#1_0" index="0" allow="pedestrian" speed="13.89" length="94.76" width="3.00" shape="28.84,222.85 101.82,162.41"/>
        <lane id="-1330003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="94.76" shape="30.82,225.24 103.80,164.80"/>
        <lane id="-1330003#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="94.76" shape="32.86,227.70 105.84,167.26"/>
    </edge>
    <edge id="-1330003#2" from="1330042" to="1330041" name="Via roundabout 09 4" priority="11" type="highway.secondary">
        <lane id="-1330003#2_0" index="0" allow="pedestrian" speed="13.89" length="39.99" width="3.00" shape="-5.04,250.91 25.76,225.40"/>
        <lane id="-1330003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.99" shape="-3.06,253.29 27.74,227.79"/>
        <lane id="-1330003#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.99" shape="-1.02,255.76 29.78,230.25"/>
    </edge>
    <edge id="-1330004#0" from="1330044" to="1330019" name="Via roundabout 09 5" priority="11" type="highway.secondary" shape="109.31,109.93 115.32,115.23 119.82,119.21">
        <lane id="-1330004#0_0" index="0" allow="pedestrian" speed="13.89" length="8.82" width="3.00" shape="116.04,105.33 120.55,109.31 122.65,111.17"/>
        <lane id="-1330004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.82" shape="113.98,107.65 118.50,111.63 120.60,113.49"/>
        <lane id="-1330004#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.82" shape="111.87,110.05 116.38,114.03 118.48,115.89"/>
    </edge>
    <edge id="-1330004#1" from="1330045" to="1330044" name="Via roundabout 09 5" priority="11" type="highway.secondary">
        <lane id="-1330004#1_0" index="0" allow="pedestrian" speed="13.89" length="33.26" width="3.00" shape="88.12,80.66 113.04,102.69"/>
        <lane id="-1330004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.26" shape="86.07,82.99 110.99,105.01"/>
        <lane id="-1330004#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.26" shape="83.95,85.39 108.87,107.41"/>
    </edge>
    <edge id="-1330004#2" from="1330046" to="1330045" name="Via roundabout 09 5" priority="11" type="highway.secondary">
        <lane id="-1330004#2_0" index="0" allow="pedestrian" speed="13.89" length="101.49" width="3.00" shape="9.07,10.81 85.12,78.02"/>
        <lane id="-1330004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="101.49" shape="7.02,13.13 83.07,80.34"/>
        <lane id="-1330004#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="101.49" shape="4.90,15.53 80.95,82.74"/>
    </edge>
    <edge id="-1330005#0" from="1330048" to="1330025" name="Via roundabout 09 6" priority="11" type="highway.secondary" shape="158.32,98.11 155.42,105.56 153.23,111.15">
        <lane id="-1330005#0_0" index="0" allow="pedestrian" speed="13.89" length="8.79" width="3.00" shape="164.96,102.84 162.78,108.43 161.76,111.03"/>
        <lane id="-1330005#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.79" shape="162.07,101.71 159.89,107.31 158.87,109.90"/>
        <lane id="-1330005#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.79" shape="159.09,100.55 156.91,106.14 155.90,108.73"/>
    </edge>
    <edge id="-1330005#1" from="1330049" to="1330048" name="Via roundabout 09 6" priority="11" type="highway.secondary">
        <lane id="-1330005#1_0" index="0" allow="pedestrian" speed="13.89" length="66.64" width="3.00" shape="190.62,37.03 166.41,99.12"/>
        <lane id="-1330005#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="66.64" shape="187.74,35.91 163.52,97.99"/>
        <lane id="-1330005#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="66.64" shape="184.75,34.74 160.54,96.83"/>
    </edge>
    <edge id="-1330005#2" from="1330050" to="1330049" name="Via roundabout 09 6" priority="11" type="highway.secondary">
        <lane id="-1330005#2_0" index="0" allow="pedestrian" speed="13.89" length="32.67" width="3.00" shape="203.94,2.87 192.08,33.31"/>
        <lane id="-1330005#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.67" shape="201.05,1.74 189.19,32.18"/>
        <lane id="-1330005#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.67" shape="198.07,0.58 186.21,31.02"/>
    </edge>
    <edge id="1330000#0" from="1330000" to="1330006" name="Rotatoria Via roundabout 09 1" priority="11" type="highway.secondary" spreadType="center" shape="172.42,139.59 171.72,145.61 169.80,151.37 166.76,156.64 162.72,161.17 157.85,164.81 152.33,167.39">
        <lane id="1330000#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.96" shape="171.86,150.25 171.27,152.03 168.06,157.58 163.81,162.36 162.27,163.50"/>
        <lane id="1330000#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.96" shape="168.62,149.86 168.33,150.71 165.46,155.70 161.63,159.98 160.89,160.54"/>
    </edge>
    <edge id="1330000#1" from="1330006" to="1330012" name="Rotatoria Via roundabout 09 1" priority="11" type="highway.secondary" spreadType="center" shape="152.33,167.39 146.42,168.82 140.34,169.03 134.33,168.02 128.66,165.81 123.54,162.52 119.20,158.27">
        <lane id="1330000#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.03" shape="142.15,170.57 140.23,170.63 133.90,169.57 127.93,167.24 126.32,166.21"/>
        <lane id="1330000#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.03" shape="141.39,167.39 140.45,167.43 134.76,166.47 129.39,164.38 128.60,163.87"/>
    </edge>
    <edge id="1330000#2" from="1330012" to="1330019" name="Rotatoria Via roundabout 09 1" priority="11" type="highway.secondary" spreadType="center" shape="119.20,158.27 115.80,153.24 113.49,147.63 112.36,141.66 112.45,135.60 113.78,129.68 116.26,124.14 119.82,119.21">
        <lane id="1330000#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.00" shape="112.67,149.83 111.95,148.09 110.76,141.80 110.85,135.41 112.25,129.17 113.03,127.44"/>
        <lane id="1330000#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="21.00" shape="115.37,148.01 115.03,147.17 113.96,141.52 114.05,135.79 115.31,130.19 115.68,129.35"/>
    </edge>
    <edge id="1330000#3" from="1330019" to="1330025" name="Rotatoria Via roundabout 09 1" priority="11" type="highway.secondary" spreadType="center" shape="119.82,119.21 124.30,115.10 129.52,111.97 135.26,109.95 141.30,109.14 147.37,109.54 153.23,111.15">
        <lane id="1330000#3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.04" shape="127.19,111.50 128.84,110.51 134.88,108.39 141.25,107.53 143.15,107.66"/>
        <lane id="1330000#3_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.04" shape="129.39,113.91 130.20,113.43 135.64,111.51 141.35,110.75 142.30,110.81"/>
    </edge>
    <edge id="1330000#4" from="1330025" to="1330000" name="Rotatoria Via roundabout 09 1" priority="11" type="highway.secondary" spreadType="center" shape="153.23,111.15 158.66,113.92 163.41,117.70 167.31,122.38 170.18,127.72 171.91,133.54 172.42,139.59">
        <lane id="1330000#4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.98" shape="163.04,115.36 164.53,116.55 168.64,121.48 171.67,127.11 172.21,128.92"/>
        <lane id="1330000#4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="14.98" shape="161.55,118.27 162.29,118.85 165.98,123.28 168.69,128.33 168.95,129.20"/>
    </edge>
    <edge id="1330001#0" from="1330000" to="1330032" name="Via roundabout 09 2" priority="11" type="highway.secondary" shape="172.42,139.59 178.44,139.69 186.47,139.82">
        <lane id="1330001#0_0" index="0" allow="pedestrian" speed="13.89" length="8.86" width="3.00" shape="175.74,131.74 178.57,131.79 184.60,131.89"/>
        <lane id="1330001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.86" shape="175.69,134.84 178.52,134.89 184.55,134.99"/>
        <lane id="1330001#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.86" shape="175.64,138.04 178.47,138.09 184.50,138.19"/>
    </edge>
    <edge id="1330001#1" from="1330032" to="1330033" name="Via roundabout 09 2" priority="11" type="highway.secondary">
        <lane id="1330001#1_0" index="0" allow="pedestrian" speed="13.89" length="49.71" width="3.00" shape="188.60,131.95 238.30,132.75"/>
        <lane id="1330001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="49.71" shape="188.55,135.05 238.25,135.85"/>
        <lane id="1330001#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="49.71" shape="188.50,138.25 238.20,139.05"/>
    </edge>
    <edge id="1330001#2" from="1330033" to="1330034" name="Via roundabout 09 2" priority="11" type="highway.secondary">
        <lane id="1330001#2_0" index="0" allow="pedestrian" speed="13.89" length="40.59" width="3.00" shape="242.30,132.81 282.88,133.46"/>
        <lane id="1330001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="40.59" shape="242.25,135.91 282.83,136.56"/>
        <lane id="1330001#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="40.59" shape="242.20,139.11 282.78,139.76"/>
    </edge>
    <edge id="1330002#0" from="1330006" to="1330036" name="Via roundabout 09 3" priority="11" type="highway.secondary" shape="152.33,167.39 154.34,173.05 157.00,180.59">
        <lane id="1330002#0_0" index="0" allow="pedestrian" speed="13.89" length="8.78" width="3.00" shape="160.86,167.79 161.79,170.42 163.78,176.08"/>
        <lane id="1330002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.78" shape="157.93,168.83 158.87,171.45 160.86,177.11"/>
        <lane id="1330002#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.78" shape="154.92,169.90 155.85,172.52 157.84,178.17"/>
    </edge>
    <edge id="1330002#1" from="1330036" to="1330037" name="Via roundabout 09 3" priority="11" type="highway.secondary">
        <lane id="1330002#1_0" index="0" allow="pedestrian" speed="13.89" length="48.82" width="3.00" shape="165.11,179.84 181.39,225.87"/>
        <lane id="1330002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="48.82" shape="162.19,180.88 178.47,226.90"/>
        <lane id="1330002#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="48.82" shape="159.18,181.94 175.45,227.97"/>
    </edge>
    <edge id="1330002#2" from="1330037" to="1330038" name="Via roundabout 09 3" priority="11" type="highway.secondary">
        <lane id="1330002#2_0" index="0" allow="pedestrian" speed="13.89" length="50.49" width="3.00" shape="182.72,229.64 199.55,277.25"/>
        <lane id="1330002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.49" shape="179.80,230.68 196.63,278.28"/>
        <lane id="1330002#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="50.49" shape="176.78,231.74 193.61,279.35"/>
    </edge>
    <edge id="1330003#0" from="1330012" to="1330040" name="Via roundabout 09 4" priority="11" type="highway.secondary" shape="119.20,158.27 114.57,162.11 108.40,167.22">
        <lane id="1330003#0_0" index="0" allow="pedestrian" speed="13.89" length="8.82" width="3.00" shape="121.77,166.40 119.61,168.19 114.98,172.03"/>
        <lane id="1330003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.82" shape="119.79,164.02 117.63,165.81 113.00,169.64"/>
        <lane id="1330003#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.82" shape="117.75,161.55 115.59,163.34 110.96,167.18"/>
    </edge>
    <edge id="1330003#1" from="1330040" to="1330041" name="Via roundabout 09 4" priority="11" type="highway.secondary">
        <lane id="1330003#1_0" index="0" allow="pedestrian" speed="13.89" length="94.76" width="3.00" shape="111.90,174.58 38.92,235.02"/>
        <lane id="1330003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="94.76" shape="109.92,172.19 36.94,232.63"/>
        <lane id="1330003#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="94.76" shape="107.88,169.73 34.90,230.17"/>
    </edge>
    <edge id="1330003#2" from="1330041" to="1330042" name="Via roundabout 09 4" priority="11" type="highway.secondary">
        <lane id="1330003#2_0" index="0" allow="pedestrian" speed="13.89" length="39.99" width="3.00" shape="35.84,237.57 5.04,263.07"/>
        <lane id="1330003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.99" shape="33.86,235.18 3.06,260.69"/>
        <lane id="1330003#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="39.99" shape="31.82,232.72 1.02,258.22"/>
    </edge>
    <edge id="1330004#0" from="1330019" to="1330044" name="Via roundabout 09 5" priority="11" type="highway.secondary" shape="119.82,119.21 115.32,115.23 109.31,109.93">
        <lane id="1330004#0_0" index="0" allow="pedestrian" speed="13.89" length="8.81" width="3.00" shape="112.18,123.00 110.09,121.15 105.58,117.18"/>
        <lane id="1330004#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.81" shape="114.24,120.68 112.14,118.83 107.64,114.85"/>
        <lane id="1330004#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.81" shape="116.36,118.28 114.26,116.43 109.75,112.45"/>
    </edge>
    <edge id="1330004#1" from="1330044" to="1330045" name="Via roundabout 09 5" priority="11" type="highway.secondary">
        <lane id="1330004#1_0" index="0" allow="pedestrian" speed="13.89" length="33.26" width="3.00" shape="102.58,114.53 77.66,92.50"/>
        <lane id="1330004#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.26" shape="104.63,112.20 79.71,90.18"/>
        <lane id="1330004#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="33.26" shape="106.75,109.80 81.83,87.78"/>
    </edge>
    <edge id="1330004#2" from="1330045" to="1330046" name="Via roundabout 09 5" priority="11" type="highway.secondary">
        <lane id="1330004#2_0" index="0" allow="pedestrian" speed="13.89" length="101.49" width="3.00" shape="74.66,89.86 -1.39,22.65"/>
        <lane id="1330004#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="101.49" shape="76.71,87.53 0.66,20.33"/>
        <lane id="1330004#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="101.49" shape="78.83,85.13 2.78,17.93"/>
    </edge>
    <edge id="1330005#0" from="1330025" to="1330048" name="Via roundabout 09 6" priority="11" type="highway.secondary" shape="153.23,111.15 155.42,105.56 158.32,98.11">
        <lane id="1330005#0_0" index="0" allow="pedestrian" speed="13.89" length="8.76" width="3.00" shape="147.05,105.27 148.06,102.69 150.23,97.11"/>
        <lane id="1330005#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.76" shape="149.94,106.40 150.95,103.81 153.12,98.23"/>
        <lane id="1330005#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="8.76" shape="152.92,107.57 153.93,104.98 156.10,99.39"/>
    </edge>
    <edge id="1330005#1" from="1330048" to="1330049" name="Via roundabout 09 6" priority="11" type="highway.secondary">
        <lane id="1330005#1_0" index="0" allow="pedestrian" speed="13.89" length="66.64" width="3.00" shape="151.69,93.38 175.90,31.29"/>
        <lane id="1330005#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="66.64" shape="154.57,94.50 178.79,32.42"/>
        <lane id="1330005#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="66.64" shape="157.56,95.67 181.77,33.58"/>
    </edge>
    <edge id="1330005#2" from="1330049" to="1330050" name="Via roundabout 09 6" priority="11" type="highway.secondary">
        <lane id="1330005#2_0" index="0" allow="pedestrian" speed="13.89" length="32.67" width="3.00" shape="177.36,27.57 189.22,-2.87"/>
        <lane id="1330005#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.67" shape="180.24,28.69 192.11,-1.74"/>
        <lane id="1330005#2_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="32.67" shape="183.23,29.86 195.09,-0.58"/>
    </edge>

    <junction id="1330000" type="priority" x="172.42" y="139.59" incLanes="-1330001#0_0 -1330001#0_1 -1330001#0_2 1330000#4_0 1330000#4_1 :1330000_w1_0" intLanes=":1330000_0_0 :1330000_0_1 :1330000_2_0 :1330000_2_1 :1330000_4_0 :1330000_4_1 :1330000_c0_0" shape="175.46,149.04 175.77,130.24 174.88,130.07 174.53,129.87 174.24,129.58 174.01,129.22 173.83,128.78 167.32,129.34 168.53,133.56 169.24,136.80 169.45,139.55 169.15,142.28 168.33,145.49 166.99,149.67 173.48,150.44 173.91,149.65 174.21,149.38 174.57,149.19 174.99,149.07">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="1330006" type="priority" x="152.33" y="167.39" incLanes="-1330002#0_0 -1330002#0_1 -1330002#0_2 1330000#0_0 1330000#0_1 :1330006_w1_0" intLanes=":1330006_0_0 :1330006_0_1 :1330006_2_0 :1330006_2_1 :1330006_4_0 :1330006_4_1 :1330006_c0_0" shape="144.55,173.58 162.27,167.29 162.12,166.41 162.19,166.01 162.36,165.63 162.62,165.29 162.97,164.98 160.19,159.07 156.65,161.65 153.86,163.44 151.36,164.59 148.69,165.25 145.39,165.61 141.01,165.81 142.53,172.16 143.42,172.29 143.79,172.49 144.10,172.77 144.35,173.13">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="1330012" type="priority" x="119.20" y="158.27" incLanes="1330000#1_0 1330000#1_1 -1330003#0_0 -1330003#0_1 -1330003#0_2 :1330012_w1_0" intLanes=":1330012_0_0 :1330012_0_1 :1330012_2_0 :1330012_2_1 :1330012_4_0 :1330012_4_1 :1330012_c0_0" shape="125.18,167.38 129.74,162.70 126.08,160.29 123.43,158.30 121.48,156.36 119.92,154.10 118.44,151.13 116.73,147.09 111.31,150.74 111.50,151.62 111.45,152.02 111.30,152.40 111.06,152.75 110.73,153.09 122.73,167.56 123.53,167.10 123.94,167.02 124.35,167.04 124.76,167.16">
        <request index="0" response="1000000" foes="1000000" cont="0"/>
        <request index="1" response="1000000" foes="1000000" cont="0"/>
        <request index="2" response="0000000" foes="0110000" cont="0"/>
        <request index="3" response="0000000" foes="0100000" cont="0"/>
        <request index="4" response="1000100" foes="1000100" cont="0"/>
        <request index="5" response="1001100" foes="1001100" cont="0"/>
        <request index="6" response="0000000" foes="0110011" cont="0"/>
    </junction>
    <junction id="1330019" type="priority" x="119.82" y="119.21" incLanes="-1330004#0_0 -1330004#0_1 -1330004#0_2 1330000#2_0 1330000#2_1 :1330019_w1_0" intLanes=":1330019_0_0 :1330019_0_1 :1330019_2_0 :1330019_2_1 :1330019_4_0 :1330019_4_1 :1330019_c0_0" shape="130.49,115.12 126.09,110.30 125.25,110.61 124.83,110.62 124.43,110.53 124.04,110.34 123.65,110.05 111.19,124.13 111.75,124.83 111.88,125.21 111.92,125.62 111.86,126.04 111.70,126.49 117.01,130.30 118.84,126.32 120.41,123.41 122.04,121.19 124.05,119.32 126.76,117.41">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="1330025" type="priority" x="153.23" y="111.15" incLanes="-1330005#0_0 -1330005#0_1 -1330005#0_2 1330000#3_0 1330000#3_1 :1330025_w1_0" intLanes=":1330025_0_0 :1330025_0_1 :1330025_2_0 :1330025_2_1 :1330025_4_0 :1330025_4_1 :1330025_c0_0" shape="160.81,119.72 163.78,113.91 163.19,113.23 163.04,112.86 162.98,112.46 163.02,112.03 163.16,111.58 145.65,104.72 145.17,105.52 144.85,105.79 144.48,105.98 144.06,106.07 143.58,106.08 141.87,112.38 146.24,112.72 149.51,113.18 152.16,113.93 154.62,115.15 157.35,117.03">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="0"/>
        <request index="2" response="1000000" foes="1000000" cont="0"/>
        <request index="3" response="1000000" foes="1000000" cont="0"/>
        <request index="4" response="0000000" foes="0000011" cont="0"/>
        <request index="5" response="0000000" foes="0000010" cont="0"/>
        <request index="6" response="0000000" foes="0001111" cont="0"/>
    </junction>
    <junction id="1330032" type="priority" x="186.47" y="139.82" incLanes="-1330001#1_0 -1330001#1_1 -1330001#1_2 1330001#0_0 1330001#0_1 1330001#0_2 :1330032_w1_0 :1330032_w0_0" intLanes=":1330032_0_0 :1330032_0_1 :1330032_2_0 :1330032_2_1 :1330032_c0_0 :1330032_c1_0" shape="188.32,149.25 188.62,130.45 184.62,130.39 184.32,149.19">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1330033" type="priority" x="240.17" y="140.68" incLanes="-1330001#2_0 -1330001#2_1 -1330001#2_2 1330001#1_0 1330001#1_1 1330001#1_2 :1330033_w1_0 :1330033_w0_0" intLanes=":1330033_0_0 :1330033_0_1 :1330033_2_0 :1330033_2_1 :1330033_c0_0 :1330033_c1_0" shape="242.02,150.11 242.32,131.31 238.32,131.25 238.02,150.05">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1330034" type="dead_end" x="282.75" y="141.36" incLanes="1330001#2_0 1330001#2_1 1330001#2_2" intLanes="" shape="282.75,141.36 282.90,131.96 282.75,141.36"/>
    <junction id="1330036" type="priority" x="157.00" y="180.59" incLanes="-1330002#1_0 -1330002#1_1 -1330002#1_2 1330002#0_0 1330002#0_1 1330002#0_2 :1330036_w1_0 :1330036_w0_0" intLanes=":1330036_0_0 :1330036_0_1 :1330036_2_0 :1330036_2_1 :1330036_c0_0 :1330036_c1_0" shape="148.80,185.61 166.53,179.34 165.20,175.58 147.47,181.83">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1330037" type="priority" x="174.61" y="230.39" incLanes="-1330002#2_0 -1330002#2_1 -1330002#2_2 1330002#1_0 1330002#1_1 1330002#1_2 :1330037_w1_0 :1330037_w0_0" intLanes=":1330037_0_0 :1330037_0_1 :1330037_2_0 :1330037_2_1 :1330037_c0_0 :1330037_c1_0" shape="166.41,235.41 184.14,229.14 182.81,225.37 165.08,231.64">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1330038" type="dead_end" x="192.10" y="279.88" incLanes="1330002#2_0 1330002#2_1 1330002#2_2" intLanes="" shape="192.10,279.88 200.96,276.75 192.10,279.88"/>
    <junction id="1330040" type="priority" x="108.40" y="167.22" incLanes="1330003#0_0 1330003#0_1 1330003#0_2 -1330003#1_0 -1330003#1_1 -1330003#1_2 :1330040_w1_0 :1330040_w0_0" intLanes=":1330040_0_0 :1330040_0_1 :1330040_2_0 :1330040_2_1 :1330040_c0_0 :1330040_c1_0" shape="115.94,173.18 103.94,158.70 100.86,161.26 112.86,175.74">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1330041" type="priority" x="32.34" y="230.21" incLanes="1330003#1_0 1330003#1_1 1330003#1_2 -1330003#2_0 -1330003#2_1 -1330003#2_2 :1330041_w1_0 :1330041_w0_0" intLanes=":1330041_0_0 :1330041_0_1 :1330041_2_0 :1330041_2_1 :1330041_c0_0 :1330041_c1_0" shape="39.88,236.17 27.88,221.69 24.80,224.25 36.79,238.73">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1330042" type="dead_end" x="0.00" y="256.99" incLanes="1330003#2_0 1330003#2_1 1330003#2_2" intLanes="" shape="0.00,256.99 6.00,264.23 0.00,256.99"/>
    <junction id="1330044" type="priority" x="109.31" y="109.93" incLanes="1330004#0_0 1330004#0_1 1330004#0_2 -1330004#1_0 -1330004#1_1 -1330004#1_2 :1330044_w1_0 :1330044_w0_0" intLanes=":1330044_0_0 :1330044_0_1 :1330044_2_0 :1330044_2_1 :1330044_c0_0 :1330044_c1_0" shape="104.59,118.30 117.03,104.20 114.04,101.56 101.59,115.65">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1330045" type="priority" x="81.39" y="85.26" incLanes="1330004#1_0 1330004#1_1 1330004#1_2 -1330004#2_0 -1330004#2_1 -1330004#2_2 :1330045_w1_0 :1330045_w0_0" intLanes=":1330045_0_0 :1330045_0_1 :1330045_2_0 :1330045_2_1 :1330045_c0_0 :1330045_c1_0" shape="76.66,93.63 89.11,79.54 86.12,76.89 73.67,90.98">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1330046" type="dead_end" x="3.84" y="16.73" incLanes="1330004#2_0 1330004#2_1 1330004#2_2" intLanes="" shape="3.84,16.73 -2.38,23.77 3.84,16.73"/>
    <junction id="1330048" type="priority" x="158.32" y="98.11" incLanes="-1330005#1_0 -1330005#1_1 -1330005#1_2 1330005#0_0 1330005#0_1 1330005#0_2 :1330048_w1_0 :1330048_w0_0" intLanes=":1330048_0_0 :1330048_0_1 :1330048_2_0 :1330048_2_1 :1330048_c0_0 :1330048_c1_0" shape="167.80,99.66 150.29,92.83 148.83,96.56 166.35,103.38">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1330049" type="priority" x="183.99" y="32.30" incLanes="-1330005#2_0 -1330005#2_1 -1330005#2_2 1330005#1_0 1330005#1_1 1330005#1_2 :1330049_w1_0 :1330049_w0_0" intLanes=":1330049_0_0 :1330049_0_1 :1330049_2_0 :1330049_2_1 :1330049_c0_0 :1330049_c1_0" shape="193.47,33.85 175.96,27.02 174.51,30.75 192.02,37.58">
        <request index="0" response="000000" foes="110000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="000000" foes="110000" cont="0"/>
        <request index="3" response="000000" foes="110000" cont="0"/>
        <request index="4" response="001111" foes="001111" cont="0"/>
        <request index="5" response="001111" foes="001111" cont="0"/>
    </junction>
    <junction id="1330050" type="dead_end" x="196.58" y="0.00" incLanes="1330005#2_0 1330005#2_1 1330005#2_2" intLanes="" shape="196.58,-0.00 187.82,-3.41 196.58,-0.00"/>

    <connection from="-1330001#0" to="1330000#0" fromLane="1" toLane="0" via=":1330000_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1330001#0" to="1330000#0" fromLane="2" toLane="1" via=":1330000_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1330001#1" to="-1330001#0" fromLane="1" toLane="1" via=":1330032_0_0" dir="s" state="M"/>
    <connection from="-1330001#1" to="-1330001#0" fromLane="2" toLane="2" via=":1330032_0_1" dir="s" state="M"/>
    <connection from="-1330001#2" to="-1330001#1" fromLane="1" toLane="1" via=":1330033_0_0" dir="s" state="M"/>
    <connection from="-1330001#2" to="-1330001#1" fromLane="2" toLane="2" via=":1330033_0_1" dir="s" state="M"/>
    <connection from="-1330002#0" to="1330000#1" fromLane="1" toLane="0" via=":1330006_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1330002#0" to="1330000#1" fromLane="2" toLane="1" via=":1330006_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1330002#1" to="-1330002#0" fromLane="1" toLane="1" via=":1330036_0_0" dir="s" state="M"/>
    <connection from="-1330002#1" to="-1330002#0" fromLane="2" toLane="2" via=":1330036_0_1" dir="s" state="M"/>
    <connection from="-1330002#2" to="-1330002#1" fromLane="1" toLane="1" via=":1330037_0_0" dir="s" state="M"/>
    <connection from="-1330002#2" to="-1330002#1" fromLane="2" toLane="2" via=":1330037_0_1" dir="s" state="M"/>
    <connection from="-1330003#0" to="1330000#2" fromLane="1" toLane="0" via=":1330012_4_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1330003#0" to="1330000#2" fromLane="2" toLane="1" via=":1330012_4_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1330003#1" to="-1330003#0" fromLane="1" toLane="1" via=":1330040_2_0" dir="s" state="M"/>
    <connection from="-1330003#1" to="-1330003#0" fromLane="2" toLane="2" via=":1330040_2_1" dir="s" state="M"/>
    <connection from="-1330003#2" to="-1330003#1" fromLane="1" toLane="1" via=":1330041_2_0" dir="s" state="M"/>
    <connection from="-1330003#2" to="-1330003#1" fromLane="2" toLane="2" via=":1330041_2_1" dir="s" state="M"/>
    <connection from="-1330004#0" to="1330000#3" fromLane="1" toLane="0" via=":1330019_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1330004#0" to="1330000#3" fromLane="2" toLane="1" via=":1330019_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1330004#1" to="-1330004#0" fromLane="1" toLane="1" via=":1330044_2_0" dir="s" state="M"/>
    <connection from="-1330004#1" to="-1330004#0" fromLane="2" toLane="2" via=":1330044_2_1" dir="s" state="M"/>
    <connection from="-1330004#2" to="-1330004#1" fromLane="1" toLane="1" via=":1330045_2_0" dir="s" state="M"/>
    <connection from="-1330004#2" to="-1330004#1" fromLane="2" toLane="2" via=":1330045_2_1" dir="s" state="M"/>
    <connection from="-1330005#0" to="1330000#4" fromLane="1" toLane="0" via=":1330025_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1330005#0" to="1330000#4" fromLane="2" toLane="1" via=":1330025_0_1" dir="r" state="m" visibility="9.00"/>
    <connection from="-1330005#1" to="-1330005#0" fromLane="1" toLane="1" via=":1330048_0_0" dir="s" state="M"/>
    <connection from="-1330005#1" to="-1330005#0" fromLane="2" toLane="2" via=":1330048_0_1" dir="s" state="M"/>
    <connection from="-1330005#2" to="-1330005#1" fromLane="1" toLane="1" via=":1330049_0_0" dir="s" state="M"/>
    <connection from="-1330005#2" to="-1330005#1" fromLane="2" toLane="2" via=":1330049_0_1" dir="s" state="M"/>
    <connection from="1330000#0" to="1330002#0" fromLane="0" toLane="1" via=":1330006_2_0" dir="r" state="m"/>
    <connection from="1330000#0" to="1330002#0" fromLane="0" toLane="2" via=":1330006_2_1" dir="r" state="m"/>
    <connection from="1330000#0" to="1330000#1" fromLane="0" toLane="0" via=":1330006_4_0" dir="s" state="M"/>
    <connection from="1330000#0" to="1330000#1" fromLane="1" toLane="1" via=":1330006_4_1" dir="s" state="M"/>
    <connection from="1330000#1" to="1330003#0" fromLane="0" toLane="1" via=":1330012_0_0" dir="r" state="m"/>
    <connection from="1330000#1" to="1330003#0" fromLane="0" toLane="2" via=":1330012_0_1" dir="r" state="m"/>
    <connection from="1330000#1" to="1330000#2" fromLane="0" toLane="0" via=":1330012_2_0" dir="s" state="M"/>
    <connection from="1330000#1" to="1330000#2" fromLane="1" toLane="1" via=":1330012_2_1" dir="s" state="M"/>
    <connection from="1330000#2" to="1330004#0" fromLane="0" toLane="1" via=":1330019_2_0" dir="r" state="m"/>
    <connection from="1330000#2" to="1330004#0" fromLane="0" toLane="2" via=":1330019_2_1" dir="r" state="m"/>
    <connection from="1330000#2" to="1330000#3" fromLane="0" toLane="0" via=":1330019_4_0" dir="s" state="M"/>
    <connection from="1330000#2" to="1330000#3" fromLane="1" toLane="1" via=":1330019_4_1" dir="s" state="M"/>
    <connection from="1330000#3" to="1330005#0" fromLane="0" toLane="1" via=":1330025_2_0" dir="r" state="m"/>
    <connection from="1330000#3" to="1330005#0" fromLane="0" toLane="2" via=":1330025_2_1" dir="r" state="m"/>
    <connection from="1330000#3" to="1330000#4" fromLane="0" toLane="0" via=":1330025_4_0" dir="s" state="M"/>
    <connection from="1330000#3" to="1330000#4" fromLane="1" toLane="1" via=":1330025_4_1" dir="s" state="M"/>
    <connection from="1330000#4" to="1330001#0" fromLane="0" toLane="1" via=":1330000_2_0" dir="r" state="m"/>
    <connection from="1330000#4" to="1330001#0" fromLane="0" toLane="2" via=":1330000_2_1" dir="r" state="m"/>
    <connection from="1330000#4" to="1330000#0" fromLane="0" toLane="0" via=":1330000_4_0" dir="s" state="M"/>
    <connection from="1330000#4" to="1330000#0" fromLane="1" toLane="1" via=":1330000_4_1" dir="s" state="M"/>
    <connection from="1330001#0" to="1330001#1" fromLane="1" toLane="1" via=":1330032_2_0" dir="s" state="M"/>
    <connection from="1330001#0" to="1330001#1" fromLane="2" toLane="2" via=":1330032_2_1" dir="s" state="M"/>
    <connection from="1330001#1" to="1330001#2" fromLane="1" toLane="1" via=":1330033_2_0" dir="s" state="M"/>
    <connection from="1330001#1" to="1330001#2" fromLane="2" toLane="2" via=":1330033_2_1" dir="s" state="M"/>
    <connection from="1330002#0" to="1330002#1" fromLane="1" toLane="1" via=":1330036_2_0" dir="s" state="M"/>
    <connection from="1330002#0" to="1330002#1" fromLane="2" toLane="2" via=":1330036_2_1" dir="s" state="M"/>
    <connection from="1330002#1" to="1330002#2" fromLane="1" toLane="1" via=":1330037_2_0" dir="s" state="M"/>
    <connection from="1330002#1" to="1330002#2" fromLane="2" toLane="2" via=":1330037_2_1" dir="s" state="M"/>
    <connection from="1330003#0" to="1330003#1" fromLane="1" toLane="1" via=":1330040_0_0" dir="s" state="M"/>
    <connection from="1330003#0" to="1330003#1" fromLane="2" toLane="2" via=":1330040_0_1" dir="s" state="M"/>
    <connection from="1330003#1" to="1330003#2" fromLane="1" toLane="1" via=":1330041_0_0" dir="s" state="M"/>
    <connection from="1330003#1" to="1330003#2" fromLane="2" toLane="2" via=":1330041_0_1" dir="s" state="M"/>
    <connection from="1330004#0" to="1330004#1" fromLane="1" toLane="1" via=":1330044_0_0" dir="s" state="M"/>
    <connection from="1330004#0" to="1330004#1" fromLane="2" toLane="2" via=":1330044_0_1" dir="s" state="M"/>
    <connection from="1330004#1" to="1330004#2" fromLane="1" toLane="1" via=":1330045_0_0" dir="s" state="M"/>
    <connection from="1330004#1" to="1330004#2" fromLane="2" toLane="2" via=":1330045_0_1" dir="s" state="M"/>
    <connection from="1330005#0" to="1330005#1" fromLane="1" toLane="1" via=":1330048_2_0" dir="s" state="M"/>
    <connection from="1330005#0" to="1330005#1" fromLane="2" toLane="2" via=":1330048_2_1" dir="s" state="M"/>
    <connection from="1330005#1" to="1330005#2" fromLane="1" toLane="1" via=":1330049_2_0" dir="s" state="M"/>
    <connection from="1330005#1" to="1330005#2" fromLane="2" toLane="2" via=":1330049_2_1" dir="s" state="M"/>

    <connection from=":1330000_0" to="1330000#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1330000_0" to="1330000#0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1330000_2" to="1330001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1330000_2" to="1330001#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1330000_4" to="1330000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330000_4" to="1330000#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1330006_0" to="1330000#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1330006_0" to="1330000#1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1330006_2" to="1330002#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1330006_2" to="1330002#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1330006_4" to="1330000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330006_4" to="1330000#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1330012_0" to="1330003#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1330012_0" to="1330003#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1330012_2" to="1330000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330012_2" to="1330000#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1330012_4" to="1330000#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1330012_4" to="1330000#2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1330019_0" to="1330000#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1330019_0" to="1330000#3" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1330019_2" to="1330004#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1330019_2" to="1330004#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1330019_4" to="1330000#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330019_4" to="1330000#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1330025_0" to="1330000#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1330025_0" to="1330000#4" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":1330025_2" to="1330005#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1330025_2" to="1330005#0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":1330025_4" to="1330000#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330025_4" to="1330000#4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1330032_0" to="-1330001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330032_0" to="-1330001#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330032_2" to="1330001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330032_2" to="1330001#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330033_0" to="-1330001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330033_0" to="-1330001#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330033_2" to="1330001#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330033_2" to="1330001#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330036_0" to="-1330002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330036_0" to="-1330002#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330036_2" to="1330002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330036_2" to="1330002#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330037_0" to="-1330002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330037_0" to="-1330002#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330037_2" to="1330002#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330037_2" to="1330002#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330040_0" to="1330003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330040_0" to="1330003#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330040_2" to="-1330003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330040_2" to="-1330003#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330041_0" to="1330003#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330041_0" to="1330003#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330041_2" to="-1330003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330041_2" to="-1330003#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330044_0" to="1330004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330044_0" to="1330004#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330044_2" to="-1330004#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330044_2" to="-1330004#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330045_0" to="1330004#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330045_0" to="1330004#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330045_2" to="-1330004#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330045_2" to="-1330004#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330048_0" to="-1330005#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330048_0" to="-1330005#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330048_2" to="1330005#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330048_2" to="1330005#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330049_0" to="-1330005#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330049_0" to="-1330005#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1330049_2" to="1330005#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1330049_2" to="1330005#2" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":1330000_c0" to=":1330000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1330001#0" to=":1330000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330000_w1" to=":1330000_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330000_w1" to="1330001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330006_c0" to=":1330006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1330002#0" to=":1330006_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330006_w1" to=":1330006_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330006_w1" to="1330002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330012_c0" to=":1330012_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1330003#0" to=":1330012_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330012_w1" to=":1330012_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330012_w1" to="1330003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330019_c0" to=":1330019_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1330004#0" to=":1330019_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330019_w1" to=":1330019_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330019_w1" to="1330004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330025_c0" to=":1330025_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1330005#0" to=":1330025_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330025_w1" to=":1330025_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330025_w1" to="1330005#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330032_c0" to=":1330032_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330032_c1" to=":1330032_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330032_w0" to=":1330032_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330032_w0" to="-1330001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1330001#1" to=":1330032_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330032_w1" to=":1330032_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330032_w1" to="1330001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1330001#0" to=":1330032_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330033_c0" to=":1330033_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330033_c1" to=":1330033_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330033_w0" to=":1330033_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330033_w0" to="-1330001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1330001#2" to=":1330033_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330033_w1" to=":1330033_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330033_w1" to="1330001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1330001#1" to=":1330033_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330034_w0" to="-1330001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1330001#2" to=":1330034_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330036_c0" to=":1330036_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330036_c1" to=":1330036_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330036_w0" to=":1330036_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330036_w0" to="-1330002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1330002#1" to=":1330036_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330036_w1" to=":1330036_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330036_w1" to="1330002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1330002#0" to=":1330036_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330037_c0" to=":1330037_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330037_c1" to=":1330037_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330037_w0" to=":1330037_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330037_w0" to="-1330002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1330002#2" to=":1330037_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330037_w1" to=":1330037_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330037_w1" to="1330002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1330002#1" to=":1330037_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330038_w0" to="-1330002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1330002#2" to=":1330038_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330040_c0" to=":1330040_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330040_c1" to=":1330040_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330040_w0" to=":1330040_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330040_w0" to="1330003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1330003#0" to=":1330040_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330040_w1" to=":1330040_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330040_w1" to="-1330003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1330003#1" to=":1330040_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330041_c0" to=":1330041_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330041_c1" to=":1330041_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330041_w0" to=":1330041_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330041_w0" to="1330003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1330003#1" to=":1330041_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330041_w1" to=":1330041_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330041_w1" to="-1330003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1330003#2" to=":1330041_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330042_w0" to="-1330003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1330003#2" to=":1330042_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330044_c0" to=":1330044_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330044_c1" to=":1330044_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330044_w0" to=":1330044_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330044_w0" to="1330004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1330004#0" to=":1330044_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330044_w1" to=":1330044_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330044_w1" to="-1330004#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1330004#1" to=":1330044_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330045_c0" to=":1330045_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330045_c1" to=":1330045_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330045_w0" to=":1330045_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330045_w0" to="1330004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1330004#1" to=":1330045_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330045_w1" to=":1330045_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330045_w1" to="-1330004#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1330004#2" to=":1330045_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330046_w0" to="-1330004#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1330004#2" to=":1330046_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330048_c0" to=":1330048_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330048_c1" to=":1330048_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330048_w0" to=":1330048_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330048_w0" to="-1330005#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1330005#1" to=":1330048_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330048_w1" to=":1330048_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330048_w1" to="1330005#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1330005#0" to=":1330048_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330049_c0" to=":1330049_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330049_c1" to=":1330049_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330049_w0" to=":1330049_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330049_w0" to="-1330005#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1330005#2" to=":1330049_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330049_w1" to=":1330049_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1330049_w1" to="1330005#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1330005#1" to=":1330049_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1330050_w0" to="-1330005#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1330005#2" to=":1330050_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="1330000 1330006 1330012 1330019 1330025" edges="1330000#0 1330000#1 1330000#2 1330000#3 1330000#4"/>

</net>
