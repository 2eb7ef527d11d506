<?xml version="1.0" encoding="UTF-8"?>
<!-- flowsim map build: scenario parma_roundabout_14, osm/parma.osm cropped to bbox 10.3260610,44.7955330,10.3298650,44.7982330, netconvert options geometry.remove ramps.guess roundabouts.guess junctions.join tls.guess-signals tls.discard-simple tls.default-type static output.street-names osm.sidewalks osm.crossings osm.turn-lanes crossings.guess no-turnarounds proj.utm no-warnings with typemaps osmNetconvert.typ.xml,osmNetconvertPedestrians.typ.xml -->
<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604959.21,-4961103.67" convBoundary="0.00,0.00,214.24,279.88" origBoundary="10.327059,44.795623,10.329739,44.798143" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0" sidewalkWidth="3.00"/>

    <edge id=":1380000_0" function="internal">
        <lane id=":1380000_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.44" length="7.21" shape="114.54,143.37 113.55,143.73 112.63,144.82 111.77,146.66 110.97,149.25"/>
    </edge>
    <edge id=":1380000_1" function="internal">
        <lane id=":1380000_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.44" length="7.22" shape="111.21,134.19 111.93,136.79 112.73,138.66 113.61,139.79 114.59,140.17"/>
    </edge>
    <edge id=":1380000_2" function="internal">
        <lane id=":1380000_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.19" shape="111.21,134.19 111.81,137.92 111.97,141.73 111.69,145.54 110.97,149.25"/>
    </edge>
    <edge id=":1380000_c0" function="crossing" crossingEdges="1380001#0 -1380001#0">
        <lane id=":1380000_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="112.62,138.54 112.51,144.94" outlineShape="114.62,138.57 114.51,144.97 114.51,145.07 114.51,144.97 114.03,145.25 113.61,145.96 113.23,146.94 113.03,147.65 110.51,144.91 110.62,138.51 113.22,135.85 113.40,136.57 113.74,137.56 114.15,138.29"/>
    </edge>
    <edge id=":1380000_w0" function="walkingarea">
        <lane id=":1380000_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="114.46,147.97 114.51,144.97 114.03,145.25 113.61,145.96 113.23,146.94 112.92,148.00 112.68,148.97"/>
    </edge>
    <edge id=":1380000_w1" function="walkingarea">
        <lane id=":1380000_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="114.62,138.57 114.67,135.57 112.92,134.53 113.13,135.49 113.40,136.57 113.74,137.56 114.15,138.29"/>
    </edge>
    <edge id=":1380013_0" function="internal">
        <lane id=":1380013_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.44" length="7.22" shape="63.02,177.44 60.37,176.89 58.35,176.76 56.94,177.04 56.15,177.74"/>
    </edge>
    <edge id=":1380013_1" function="internal">
        <lane id=":1380013_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.19" shape="63.02,177.44 59.42,176.28 55.95,174.69 52.69,172.72 49.70,170.40"/>
    </edge>
    <edge id=":1380013_2" function="internal">
        <lane id=":1380013_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.43" length="7.22" shape="53.32,176.24 53.46,175.19 52.90,173.87 51.65,172.27 49.70,170.40"/>
    </edge>
    <edge id=":1380013_c0" function="crossing" crossingEdges="1380002#0 -1380002#0">
        <lane id=":1380013_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="58.50,176.72 52.85,173.72" outlineShape="57.56,178.49 51.91,175.49 51.82,175.44 51.91,175.49 51.88,174.94 51.44,174.23 50.73,173.46 50.20,172.96 53.78,171.95 59.44,174.95 60.63,178.47 59.90,178.31 58.87,178.17 58.03,178.20"/>
    </edge>
    <edge id=":1380013_w0" function="walkingarea">
        <lane id=":1380013_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="49.26,174.08 51.91,175.49 51.88,174.94 51.44,174.23 50.73,173.46 49.93,172.70 49.18,172.06"/>
    </edge>
    <edge id=":1380013_w1" function="walkingarea">
        <lane id=":1380013_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="57.56,178.49 60.21,179.89 61.94,178.81 60.98,178.55 59.90,178.31 58.87,178.17 58.03,178.20"/>
    </edge>
    <edge id=":1380027_0" function="internal">
        <lane id=":1380027_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.44" length="7.23" shape="57.36,103.91 58.13,104.64 59.53,104.97 61.56,104.90 64.22,104.44"/>
    </edge>
    <edge id=":1380027_1" function="internal">
        <lane id=":1380027_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.43" length="7.22" shape="50.68,111.04 52.68,109.23 53.98,107.67 54.59,106.37 54.49,105.32"/>
    </edge>
    <edge id=":1380027_2" function="internal">
        <lane id=":1380027_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="15.19" shape="50.68,111.04 53.74,108.82 57.06,106.95 60.59,105.48 64.22,104.44"/>
    </edge>
    <edge id=":1380027_c0" function="crossing" crossingEdges="1380003#0 -1380003#0">
        <lane id=":1380027_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="53.93,107.82 59.68,105.01" outlineShape="53.05,106.03 58.80,103.21 58.89,103.17 58.80,103.21 59.26,103.51 60.09,103.57 61.13,103.46 61.87,103.32 60.56,106.80 54.81,109.62 51.26,108.50 51.81,108.01 52.54,107.26 53.00,106.57"/>
    </edge>
    <edge id=":1380027_w0" function="walkingarea">
        <lane id=":1380027_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="61.49,101.89 58.80,103.21 59.26,103.51 60.09,103.57 61.13,103.46 62.22,103.26 63.19,103.04"/>
    </edge>
    <edge id=":1380027_w1" function="walkingarea">
        <lane id=":1380027_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="53.05,106.03 50.36,107.34 50.21,109.37 50.98,108.74 51.81,108.01 52.54,107.26 53.00,106.57"/>
    </edge>
    <edge id=":1380041_0" function="internal">
        <lane id=":1380041_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="127.95,143.59 123.95,143.53"/>
    </edge>
    <edge id=":1380041_1" function="internal">
        <lane id=":1380041_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="124.01,140.33 128.01,140.39"/>
    </edge>
    <edge id=":1380041_c0" function="crossing" crossingEdges="1380001#1 -1380001#1">
        <lane id=":1380041_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="126.03,138.76 125.93,145.16" outlineShape="128.03,138.69 127.93,145.19 123.93,145.23 123.88,148.13 127.88,148.19 127.93,145.19 123.93,145.13 127.93,145.19 123.93,145.13 124.03,138.73"/>
    </edge>
    <edge id=":1380041_c1" function="crossing" crossingEdges="-1380001#0 1380001#0">
        <lane id=":1380041_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="125.93,145.16 126.03,138.76" outlineShape="123.93,145.13 124.03,138.73 128.03,138.79 128.08,135.79 124.08,135.73 124.03,138.63 128.03,138.79 127.93,145.19 123.93,145.13 123.88,148.13 127.88,148.19 127.93,145.19"/>
    </edge>
    <edge id=":1380041_w0" function="walkingarea">
        <lane id=":1380041_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="127.93,145.19 123.93,145.13 123.88,148.13 127.88,148.19 127.93,145.19 123.93,145.13"/>
    </edge>
    <edge id=":1380041_w1" function="walkingarea">
        <lane id=":1380041_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="124.03,138.73 128.03,138.79 128.08,135.79 124.08,135.73 124.03,138.73 128.03,138.79"/>
    </edge>
    <edge id=":1380042_0" function="internal">
        <lane id=":1380042_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="168.07,144.25 164.07,144.19"/>
    </edge>
    <edge id=":1380042_1" function="internal">
        <lane id=":1380042_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="164.13,140.99 168.13,141.05"/>
    </edge>
    <edge id=":1380042_c0" function="crossing" crossingEdges="1380001#2 -1380001#2">
        <lane id=":1380042_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="166.15,139.42 166.05,145.82" outlineShape="168.15,139.45 168.05,145.85 164.05,145.79 164.00,148.79 168.00,148.85 168.05,145.95 164.05,145.79 164.15,139.39 168.15,139.45 168.20,136.45 164.20,136.39 164.15,139.39"/>
    </edge>
    <edge id=":1380042_c1" function="crossing" crossingEdges="-1380001#1 1380001#1">
        <lane id=":1380042_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="166.05,145.82 166.15,139.42" outlineShape="164.05,145.89 164.15,139.39 168.15,139.45 164.15,139.39 168.15,139.45 168.05,145.85 164.05,145.79 164.00,148.79 168.00,148.85 168.05,145.85"/>
    </edge>
    <edge id=":1380042_w0" function="walkingarea">
        <lane id=":1380042_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="168.05,145.85 164.05,145.79 164.00,148.79 168.00,148.85 168.05,145.85 164.05,145.79"/>
    </edge>
    <edge id=":1380042_w1" function="walkingarea">
        <lane id=":1380042_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="164.15,139.39 168.15,139.45 168.20,136.45 164.20,136.39 164.15,139.39 168.15,139.45"/>
    </edge>
    <edge id=":1380043_w0" function="walkingarea">
        <lane id=":1380043_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="214.19,146.61 214.14,149.61 214.34,137.21 214.29,140.21"/>
    </edge>
    <edge id=":1380045_0" function="internal">
        <lane id=":1380045_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="51.75,186.02 49.87,189.56"/>
    </edge>
    <edge id=":1380045_1" function="internal">
        <lane id=":1380045_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="47.05,188.05 48.92,184.52"/>
    </edge>
    <edge id=":1380045_c0" function="crossing" crossingEdges="-1380002#0 1380002#0">
        <lane id=":1380045_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="46.57,185.54 52.23,188.54" outlineShape="47.51,183.77 53.16,186.77 51.29,190.31 53.93,191.72 55.81,188.18 53.25,186.82 51.29,190.31 45.64,187.31 43.87,186.36 45.64,187.30"/>
    </edge>
    <edge id=":1380045_c1" function="crossing" crossingEdges="1380002#1 -1380002#1">
        <lane id=":1380045_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="52.23,188.54 46.57,185.54" outlineShape="51.29,190.31 45.64,187.30 47.42,183.73 44.86,182.37 42.99,185.89 45.64,187.30 47.51,183.77 45.64,187.31 47.51,183.77 53.16,186.78 51.29,190.31 51.37,190.36"/>
    </edge>
    <edge id=":1380045_w0" function="walkingarea">
        <lane id=":1380045_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="53.16,186.78 51.29,190.31 53.93,191.72 55.81,188.18 53.16,186.77 51.29,190.31"/>
    </edge>
    <edge id=":1380045_w1" function="walkingarea">
        <lane id=":1380045_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="45.64,187.31 47.51,183.77 44.86,182.37 42.99,185.89 45.64,187.30 47.51,183.77"/>
    </edge>
    <edge id=":1380046_0" function="internal">
        <lane id=":1380046_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="33.32,220.67 31.44,224.20"/>
    </edge>
    <edge id=":1380046_1" function="internal">
        <lane id=":1380046_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="28.62,222.69 30.50,219.16"/>
    </edge>
    <edge id=":1380046_c0" function="crossing" crossingEdges="-1380002#1 1380002#1">
        <lane id=":1380046_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="28.14,220.18 33.80,223.18" outlineShape="29.08,218.41 34.73,221.42 32.86,224.95 35.50,226.36 37.38,222.83 34.82,221.46 32.86,224.95 27.21,221.94 29.08,218.41 26.44,217.00 24.56,220.53 27.21,221.94"/>
    </edge>
    <edge id=":1380046_c1" function="crossing" crossingEdges="1380002#2 -1380002#2">
        <lane id=":1380046_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="33.79,223.18 28.15,220.18" outlineShape="32.86,224.95 27.21,221.94 29.00,218.36 26.44,217.00 24.56,220.53 27.21,221.94 29.08,218.41 27.21,221.94 29.08,218.41 34.73,221.42 32.94,225.00 35.50,226.36 37.38,222.83 34.73,221.42"/>
    </edge>
    <edge id=":1380046_w0" function="walkingarea">
        <lane id=":1380046_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="34.73,221.42 32.86,224.95 35.50,226.36 37.38,222.83 34.73,221.42 32.86,224.95"/>
    </edge>
    <edge id=":1380046_w1" function="walkingarea">
        <lane id=":1380046_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="27.21,221.94 29.08,218.41 26.44,217.00 24.56,220.53 27.21,221.94 29.08,218.41"/>
    </edge>
    <edge id=":1380047_w0" function="walkingarea">
        <lane id=":1380047_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="-2.82,278.38 -5.47,276.97 5.47,282.79 2.82,281.38"/>
    </edge>
    <edge id=":1380049_0" function="internal">
        <lane id=":1380049_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="50.36,96.91 48.59,93.32"/>
    </edge>
    <edge id=":1380049_1" function="internal">
        <lane id=":1380049_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="51.46,91.91 53.23,95.50"/>
    </edge>
    <edge id=":1380049_c0" function="crossing" crossingEdges="-1380003#0 1380003#0">
        <lane id=":1380049_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="53.78,93.00 48.04,95.82" outlineShape="54.66,94.79 48.92,97.62 47.16,94.03 44.46,95.35 46.23,98.94 48.83,97.66 47.16,94.03 52.90,91.20 54.66,94.79 57.36,93.47 55.59,89.88 52.90,91.20"/>
    </edge>
    <edge id=":1380049_c1" function="crossing" crossingEdges="1380003#1 -1380003#1">
        <lane id=":1380049_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="48.04,95.82 53.78,93.00" outlineShape="47.16,94.03 52.90,91.20 54.66,94.79 52.90,91.20 54.66,94.79 48.92,97.62"/>
    </edge>
    <edge id=":1380049_w0" function="walkingarea">
        <lane id=":1380049_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="48.92,97.62 47.16,94.03 44.46,95.35 46.23,98.94 48.92,97.62 47.16,94.03"/>
    </edge>
    <edge id=":1380049_w1" function="walkingarea">
        <lane id=":1380049_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="52.90,91.20 54.66,94.79 57.36,93.47 55.59,89.88 52.90,91.20 54.66,94.79"/>
    </edge>
    <edge id=":1380050_0" function="internal">
        <lane id=":1380050_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="27.67,50.70 25.90,47.11"/>
    </edge>
    <edge id=":1380050_1" function="internal">
        <lane id=":1380050_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="4.00" shape="28.78,45.70 30.54,49.29"/>
    </edge>
    <edge id=":1380050_c0" function="crossing" crossingEdges="-1380003#1 1380003#1">
        <lane id=":1380050_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="31.09,46.79 25.35,49.61" outlineShape="31.97,48.58 26.23,51.41 24.47,47.81 21.77,49.14 23.54,52.73 26.14,51.45 24.47,47.82 30.21,44.99"/>
    </edge>
    <edge id=":1380050_c1" function="crossing" crossingEdges="1380003#2 -1380003#2">
        <lane id=":1380050_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="25.35,49.61 31.09,46.79" outlineShape="24.47,47.81 30.21,45.00 33.77,47.70 34.67,47.26 32.91,43.67 30.21,44.99 31.97,48.59 30.21,44.99 31.97,48.59 26.23,51.41"/>
    </edge>
    <edge id=":1380050_w0" function="walkingarea">
        <lane id=":1380050_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="26.23,51.41 24.47,47.81 21.77,49.14 23.54,52.73 26.23,51.41 24.47,47.82"/>
    </edge>
    <edge id=":1380050_w1" function="walkingarea">
        <lane id=":1380050_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.33" width="4.00" shape="30.21,44.99 31.97,48.58 34.67,47.26 32.91,43.67 30.21,44.99 31.97,48.59"/>
    </edge>
    <edge id=":1380051_w0" function="walkingarea">
        <lane id=":1380051_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.40" width="3.00" shape="7.44,-1.41 10.14,-2.73 -1.00,2.73 1.70,1.41"/>
    </edge>

    <edge id="-1380001#0" from="1380041" to="1380000" name="Via roundabout 14 2" priority="10" type="highway.tertiary" shape="125.98,141.96 117.96,141.83 111.94,141.73">
        <lane id="-1380001#0_0" index="0" allow="pedestrian" speed="13.89" length="9.42" width="3.00" shape="123.90,146.63 117.88,146.53 114.49,146.47"/>
        <lane id="-1380001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.42" shape="123.95,143.53 117.93,143.43 114.54,143.37"/>
    </edge>
    <edge id="-1380001#1" from="1380042" to="1380041" name="Via roundabout 14 2" priority="10" type="highway.tertiary">
        <lane id="-1380001#1_0" index="0" allow="pedestrian" speed="13.89" length="36.13" width="3.00" shape="164.02,147.29 127.90,146.69"/>
        <lane id="-1380001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="36.13" shape="164.07,144.19 127.95,143.59"/>
    </edge>
    <edge id="-1380001#2" from="1380043" to="1380042" name="Via roundabout 14 2" priority="10" type="highway.tertiary">
        <lane id="-1380001#2_0" index="0" allow="pedestrian" speed="13.89" length="46.15" width="3.00" shape="214.16,148.11 168.02,147.35"/>
        <lane id="-1380001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="46.15" shape="214.21,145.01 168.07,144.25"/>
    </edge>
    <edge id="-1380002#0" from="1380045" to="1380013" name="Via roundabout 14 3" priority="10" type="highway.tertiary" shape="49.40,187.04 53.16,179.96 55.97,174.66">
        <lane id="-1380002#0_0" index="0" allow="pedestrian" speed="13.89" length="9.38" width="3.00" shape="46.19,183.07 49.01,177.76 50.58,174.78"/>
        <lane id="-1380002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.38" shape="48.92,184.52 51.75,179.21 53.32,176.24"/>
    </edge>
    <edge id="-1380002#1" from="1380046" to="1380045" name="Via roundabout 14 3" priority="10" type="highway.tertiary">
        <lane id="-1380002#1_0" index="0" allow="pedestrian" speed="13.89" length="35.24" width="3.00" shape="27.76,217.71 44.31,186.60"/>
        <lane id="-1380002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.24" shape="30.50,219.16 47.05,188.05"/>
    </edge>
    <edge id="-1380002#2" from="1380047" to="1380046" name="Via roundabout 14 3" priority="10" type="highway.tertiary">
        <lane id="-1380002#2_0" index="0" allow="pedestrian" speed="13.89" length="63.93" width="3.00" shape="-4.15,277.67 25.88,221.24"/>
        <lane id="-1380002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="63.93" shape="-1.41,279.13 28.62,222.69"/>
    </edge>
    <edge id="-1380003#0" from="1380049" to="1380027" name="Via roundabout 14 4" priority="10" type="highway.tertiary" shape="50.91,94.41 54.44,101.59 57.08,106.98">
        <lane id="-1380003#0_0" index="0" allow="pedestrian" speed="13.89" length="9.38" width="3.00" shape="56.01,94.13 58.66,99.52 60.14,102.55"/>
        <lane id="-1380003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.38" shape="53.23,95.50 55.88,100.88 57.36,103.91"/>
    </edge>
    <edge id="-1380003#1" from="1380050" to="1380049" name="Via roundabout 14 4" priority="10" type="highway.tertiary">
        <lane id="-1380003#1_0" index="0" allow="pedestrian" speed="13.89" length="47.48" width="3.00" shape="33.32,47.92 54.25,90.54"/>
        <lane id="-1380003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.48" shape="30.54,49.29 51.46,91.91"/>
    </edge>
    <edge id="-1380003#2" from="1380051" to="1380050" name="Via roundabout 14 4" priority="10" type="highway.tertiary">
        <lane id="-1380003#2_0" index="0" allow="pedestrian" speed="13.89" length="51.69" width="3.00" shape="8.79,-2.07 31.56,44.33"/>
        <lane id="-1380003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="51.69" shape="6.01,-0.70 28.78,45.70"/>
    </edge>
    <edge id="1380000#0" from="1380000" to="1380013" name="Rotatoria Via roundabout 14 1" priority="10" type="highway.tertiary" spreadType="center" shape="111.94,141.73 111.38,147.67 109.88,153.43 107.51,158.91 104.30,163.94 100.34,168.41 95.73,172.20 90.58,175.23 85.02,177.43 79.17,178.72 73.21,179.09 67.26,178.53 61.46,177.04 55.97,174.66">
        <lane id="1380000#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="62.47" shape="110.97,149.25 109.88,153.43 107.51,158.91 104.30,163.94 100.34,168.41 95.73,172.20 90.58,175.23 85.02,177.43 79.17,178.72 73.21,179.09 67.26,178.53 63.02,177.44"/>
    </edge>
    <edge id="1380000#1" from="1380013" to="1380027" name="Rotatoria Via roundabout 14 1" priority="10" type="highway.tertiary" spreadType="center" shape="55.97,174.66 50.92,171.47 46.44,167.53 42.63,162.94 39.59,157.80 37.39,152.25 36.09,146.44 35.72,140.49 36.28,134.55 37.78,128.78 40.15,123.31 43.36,118.28 47.32,113.81 51.93,110.01 57.08,106.98">
        <lane id="1380000#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="68.35" shape="49.70,170.40 46.44,167.53 42.63,162.94 39.59,157.80 37.39,152.25 36.09,146.44 35.72,140.49 36.28,134.55 37.78,128.78 40.15,123.31 43.36,118.28 47.32,113.81 50.68,111.04"/>
    </edge>
    <edge id="1380000#2" from="1380027" to="1380000" name="Rotatoria Via roundabout 14 1" priority="10" type="highway.tertiary" spreadType="center" shape="57.08,106.98 62.64,104.79 68.48,103.49 74.45,103.12 80.40,103.68 86.20,105.18 91.68,107.55 96.73,110.74 101.22,114.69 105.03,119.29 108.07,124.41 110.26,129.96 111.57,135.78 111.94,141.73">
        <lane id="1380000#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="11.11" length="62.47" shape="64.22,104.44 68.48,103.49 74.45,103.12 80.40,103.68 86.20,105.18 91.68,107.55 96.73,110.74 101.22,114.69 105.03,119.29 108.07,124.41 110.26,129.96 111.21,134.19"/>
    </edge>
    <edge id="1380001#0" from="1380000" to="1380041" name="Via roundabout 14 2" priority="10" type="highway.tertiary" shape="111.94,141.73 117.96,141.83 125.98,141.96">
        <lane id="1380001#0_0" index="0" allow="pedestrian" speed="13.89" length="9.42" width="3.00" shape="114.64,137.07 118.04,137.13 124.06,137.23"/>
        <lane id="1380001#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.42" shape="114.59,140.17 117.99,140.23 124.01,140.33"/>
    </edge>
    <edge id="1380001#1" from="1380041" to="1380042" name="Via roundabout 14 2" priority="10" type="highway.tertiary">
        <lane id="1380001#1_0" index="0" allow="pedestrian" speed="13.89" length="36.13" width="3.00" shape="128.06,137.29 164.18,137.89"/>
        <lane id="1380001#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="36.13" shape="128.01,140.39 164.13,140.99"/>
    </edge>
    <edge id="1380001#2" from="1380042" to="1380043" name="Via roundabout 14 2" priority="10" type="highway.tertiary">
        <lane id="1380001#2_0" index="0" allow="pedestrian" speed="13.89" length="46.15" width="3.00" shape="168.18,137.95 214.32,138.71"/>
        <lane id="1380001#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="46.15" shape="168.13,141.05 214.27,141.81"/>
    </edge>
    <edge id="1380002#0" from="1380013" to="1380045" name="Via roundabout 14 3" priority="10" type="highway.tertiary" shape="55.97,174.66 53.16,179.96 49.40,187.04">
        <lane id="1380002#0_0" index="0" allow="pedestrian" speed="13.89" length="9.38" width="3.00" shape="58.89,179.19 57.31,182.16 54.49,187.48"/>
        <lane id="1380002#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.38" shape="56.15,177.74 54.57,180.71 51.75,186.02"/>
    </edge>
    <edge id="1380002#1" from="1380045" to="1380046" name="Via roundabout 14 3" priority="10" type="highway.tertiary">
        <lane id="1380002#1_0" index="0" allow="pedestrian" speed="13.89" length="35.24" width="3.00" shape="52.61,191.01 36.06,222.12"/>
        <lane id="1380002#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="35.24" shape="49.87,189.56 33.32,220.67"/>
    </edge>
    <edge id="1380002#2" from="1380046" to="1380047" name="Via roundabout 14 3" priority="10" type="highway.tertiary">
        <lane id="1380002#2_0" index="0" allow="pedestrian" speed="13.89" length="63.93" width="3.00" shape="34.18,225.65 4.15,282.09"/>
        <lane id="1380002#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="63.93" shape="31.44,224.20 1.41,280.63"/>
    </edge>
    <edge id="1380003#0" from="1380027" to="1380049" name="Via roundabout 14 4" priority="10" type="highway.tertiary" shape="57.08,106.98 54.44,101.59 50.91,94.41">
        <lane id="1380003#0_0" index="0" allow="pedestrian" speed="13.89" length="9.37" width="3.00" shape="51.70,106.69 50.22,103.66 47.57,98.28"/>
        <lane id="1380003#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="9.37" shape="54.49,105.32 53.00,102.30 50.36,96.91"/>
    </edge>
    <edge id="1380003#1" from="1380049" to="1380050" name="Via roundabout 14 4" priority="10" type="highway.tertiary">
        <lane id="1380003#1_0" index="0" allow="pedestrian" speed="13.89" length="47.48" width="3.00" shape="45.81,94.69 24.88,52.07"/>
        <lane id="1380003#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="47.48" shape="48.59,93.32 27.67,50.70"/>
    </edge>
    <edge id="1380003#2" from="1380050" to="1380051" name="Via roundabout 14 4" priority="10" type="highway.tertiary">
        <lane id="1380003#2_0" index="0" allow="pedestrian" speed="13.89" length="51.69" width="3.00" shape="23.12,48.47 0.35,2.07"/>
        <lane id="1380003#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="51.69" shape="25.90,47.11 3.13,0.70"/>
    </edge>

    <junction id="1380000" type="priority" x="111.94" y="141.73" incLanes="-1380001#0_0 -1380001#0_1 1380000#2_0 :1380000_w1_0" intLanes=":1380000_0_0 :1380000_1_0 :1380000_2_0 :1380000_c0_0" shape="114.46,147.97 114.67,135.57 113.79,135.40 113.45,135.19 113.18,134.90 112.97,134.53 112.83,134.09 109.59,134.29 110.27,137.40 110.67,139.75 110.78,141.71 110.61,143.68 110.13,146.01 109.36,149.09 112.58,149.40 112.96,148.60 113.24,148.32 113.59,148.12 113.99,148.01">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1380013" type="priority" x="55.97" y="174.66" incLanes="1380000#0_0 -1380002#0_0 -1380002#0_1 :1380013_w1_0" intLanes=":1380013_0_0 :1380013_1_0 :1380013_2_0 :1380013_c0_0" shape="62.38,178.93 63.66,175.95 60.59,175.14 58.31,174.43 56.51,173.63 54.84,172.59 52.97,171.11 50.57,169.03 48.83,171.77 49.38,172.46 49.50,172.84 49.52,173.24 49.44,173.65 49.26,174.08 60.21,179.89 60.77,179.19 61.11,178.98 61.49,178.87 61.91,178.85">
        <request index="0" response="1000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="1010" foes="1010" cont="0"/>
        <request index="3" response="0000" foes="0101" cont="0"/>
    </junction>
    <junction id="1380027" type="priority" x="57.08" y="106.98" incLanes="-1380003#0_0 -1380003#0_1 1380000#1_0 :1380027_w1_0" intLanes=":1380027_0_0 :1380027_1_0 :1380027_2_0 :1380027_c0_0" shape="64.81,105.95 63.62,102.93 62.74,102.96 62.36,102.83 62.03,102.61 61.74,102.30 61.49,101.89 50.36,107.34 50.59,108.20 50.56,108.59 50.43,108.97 50.19,109.32 49.86,109.65 51.50,112.44 53.97,110.43 55.89,109.02 57.59,108.03 59.42,107.30 61.71,106.66">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="1380041" type="priority" x="125.98" y="141.96" incLanes="-1380001#1_0 -1380001#1_1 1380001#0_0 1380001#0_1 :1380041_w1_0 :1380041_w0_0" intLanes=":1380041_0_0 :1380041_1_0 :1380041_c0_0 :1380041_c1_0" shape="127.88,148.19 128.08,135.79 124.08,135.73 123.88,148.13">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1380042" type="priority" x="166.10" y="142.62" incLanes="-1380001#2_0 -1380001#2_1 1380001#1_0 1380001#1_1 :1380042_w1_0 :1380042_w0_0" intLanes=":1380042_0_0 :1380042_1_0 :1380042_c0_0 :1380042_c1_0" shape="168.00,148.85 168.20,136.45 164.20,136.39 164.00,148.79">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1380043" type="dead_end" x="214.24" y="143.41" incLanes="1380001#2_0 1380001#2_1" intLanes="" shape="214.24,143.41 214.34,137.21 214.24,143.41"/>
    <junction id="1380045" type="priority" x="49.40" y="187.04" incLanes="1380002#0_0 1380002#0_1 -1380002#1_0 -1380002#1_1 :1380045_w1_0 :1380045_w0_0" intLanes=":1380045_0_0 :1380045_1_0 :1380045_c0_0 :1380045_c1_0" shape="55.81,188.18 44.86,182.37 42.99,185.89 53.93,191.72">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1380046" type="priority" x="30.97" y="221.68" incLanes="1380002#1_0 1380002#1_1 -1380002#2_0 -1380002#2_1 :1380046_w1_0 :1380046_w0_0" intLanes=":1380046_0_0 :1380046_1_0 :1380046_c0_0 :1380046_c1_0" shape="37.38,222.83 26.44,217.00 24.56,220.53 35.50,226.36">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1380047" type="dead_end" x="0.00" y="279.88" incLanes="1380002#2_0 1380002#2_1" intLanes="" shape="-0.00,279.88 5.47,282.79 -0.00,279.88"/>
    <junction id="1380049" type="priority" x="50.91" y="94.41" incLanes="1380003#0_0 1380003#0_1 -1380003#1_0 -1380003#1_1 :1380049_w1_0 :1380049_w0_0" intLanes=":1380049_0_0 :1380049_1_0 :1380049_c0_0 :1380049_c1_0" shape="46.23,98.94 57.36,93.47 55.59,89.88 44.46,95.35">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1380050" type="priority" x="28.22" y="48.20" incLanes="1380003#1_0 1380003#1_1 -1380003#2_0 -1380003#2_1 :1380050_w1_0 :1380050_w0_0" intLanes=":1380050_0_0 :1380050_1_0 :1380050_c0_0 :1380050_c1_0" shape="23.54,52.73 34.67,47.26 32.91,43.67 21.77,49.14">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="1380051" type="dead_end" x="4.57" y="0.00" incLanes="1380003#2_0 1380003#2_1" intLanes="" shape="4.57,0.00 -1.00,2.73 4.57,0.00"/>

    <connection from="-1380001#0" to="1380000#0" fromLane="1" toLane="0" via=":1380000_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1380001#1" to="-1380001#0" fromLane="1" toLane="1" via=":1380041_0_0" dir="s" state="M"/>
    <connection from="-1380001#2" to="-1380001#1" fromLane="1" toLane="1" via=":1380042_0_0" dir="s" state="M"/>
    <connection from="-1380002#0" to="1380000#1" fromLane="1" toLane="0" via=":1380013_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1380002#1" to="-1380002#0" fromLane="1" toLane="1" via=":1380045_1_0" dir="s" state="M"/>
    <connection from="-1380002#2" to="-1380002#1" fromLane="1" toLane="1" via=":1380046_1_0" dir="s" state="M"/>
    <connection from="-1380003#0" to="1380000#2" fromLane="1" toLane="0" via=":1380027_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="-1380003#1" to="-1380003#0" fromLane="1" toLane="1" via=":1380049_1_0" dir="s" state="M"/>
    <connection from="-1380003#2" to="-1380003#1" fromLane="1" toLane="1" via=":1380050_1_0" dir="s" state="M"/>
    <connection from="1380000#0" to="1380002#0" fromLane="0" toLane="1" via=":1380013_0_0" dir="r" state="m"/>
    <connection from="1380000#0" to="1380000#1" fromLane="0" toLane="0" via=":1380013_1_0" dir="s" state="M"/>
    <connection from="1380000#1" to="1380003#0" fromLane="0" toLane="1" via=":1380027_1_0" dir="r" state="m"/>
    <connection from="1380000#1" to="1380000#2" fromLane="0" toLane="0" via=":1380027_2_0" dir="s" state="M"/>
    <connection from="1380000#2" to="1380001#0" fromLane="0" toLane="1" via=":1380000_1_0" dir="r" state="m"/>
    <connection from="1380000#2" to="1380000#0" fromLane="0" toLane="0" via=":1380000_2_0" dir="s" state="M"/>
    <connection from="1380001#0" to="1380001#1" fromLane="1" toLane="1" via=":1380041_1_0" dir="s" state="M"/>
    <connection from="1380001#1" to="1380001#2" fromLane="1" toLane="1" via=":1380042_1_0" dir="s" state="M"/>
    <connection from="1380002#0" to="1380002#1" fromLane="1" toLane="1" via=":1380045_0_0" dir="s" state="M"/>
    <connection from="1380002#1" to="1380002#2" fromLane="1" toLane="1" via=":1380046_0_0" dir="s" state="M"/>
    <connection from="1380003#0" to="1380003#1" fromLane="1" toLane="1" via=":1380049_0_0" dir="s" state="M"/>
    <connection from="1380003#1" to="1380003#2" fromLane="1" toLane="1" via=":1380050_0_0" dir="s" state="M"/>

    <connection from=":1380000_0" to="1380000#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1380000_1" to="1380001#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1380000_2" to="1380000#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380013_0" to="1380002#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1380013_1" to="1380000#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380013_2" to="1380000#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1380027_0" to="1380000#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1380027_1" to="1380003#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1380027_2" to="1380000#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380041_0" to="-1380001#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1380041_1" to="1380001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1380042_0" to="-1380001#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1380042_1" to="1380001#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1380045_0" to="1380002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1380045_1" to="-1380002#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1380046_0" to="1380002#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1380046_1" to="-1380002#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1380049_0" to="1380003#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1380049_1" to="-1380003#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1380050_0" to="1380003#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1380050_1" to="-1380003#1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":1380000_c0" to=":1380000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1380001#0" to=":1380000_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380000_w1" to=":1380000_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380000_w1" to="1380001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380013_c0" to=":1380013_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1380002#0" to=":1380013_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380013_w1" to=":1380013_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380013_w1" to="1380002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380027_c0" to=":1380027_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1380003#0" to=":1380027_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380027_w1" to=":1380027_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380027_w1" to="1380003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380041_c0" to=":1380041_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380041_c1" to=":1380041_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380041_w0" to=":1380041_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1380041_w0" to="-1380001#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1380001#1" to=":1380041_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380041_w1" to=":1380041_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1380041_w1" to="1380001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1380001#0" to=":1380041_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380042_c0" to=":1380042_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380042_c1" to=":1380042_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380042_w0" to=":1380042_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1380042_w0" to="-1380001#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1380001#2" to=":1380042_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380042_w1" to=":1380042_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1380042_w1" to="1380001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1380001#1" to=":1380042_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380043_w0" to="-1380001#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1380001#2" to=":1380043_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380045_c0" to=":1380045_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380045_c1" to=":1380045_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380045_w0" to=":1380045_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1380045_w0" to="1380002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1380002#0" to=":1380045_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380045_w1" to=":1380045_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1380045_w1" to="-1380002#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1380002#1" to=":1380045_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380046_c0" to=":1380046_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380046_c1" to=":1380046_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380046_w0" to=":1380046_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1380046_w0" to="1380002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1380002#1" to=":1380046_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380046_w1" to=":1380046_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1380046_w1" to="-1380002#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1380002#2" to=":1380046_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380047_w0" to="-1380002#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1380002#2" to=":1380047_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380049_c0" to=":1380049_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380049_c1" to=":1380049_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380049_w0" to=":1380049_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1380049_w0" to="1380003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1380003#0" to=":1380049_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380049_w1" to=":1380049_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1380049_w1" to="-1380003#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1380003#1" to=":1380049_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380050_c0" to=":1380050_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380050_c1" to=":1380050_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380050_w0" to=":1380050_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1380050_w0" to="1380003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1380003#1" to=":1380050_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380050_w1" to=":1380050_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1380050_w1" to="-1380003#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-1380003#2" to=":1380050_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1380051_w0" to="-1380003#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1380003#2" to=":1380051_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="1380000 1380013 1380027" edges="1380000#0 1380000#1 1380000#2"/>

</net>
