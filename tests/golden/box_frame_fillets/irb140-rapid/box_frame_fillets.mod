MODULE MOD_box_frame_fillets
  ! box_frame_fillets from box_frame_fillets.dxf, written by cad2robot for irb140 (ABB IRC5 RAPID)
  ! work object: drawing origin; tool: tWeldGun
  ! cad2robot id 65e79517
  ! torch tWeldGun: TCP in the flange (tool0) frame, mm; mass kg; centre of gravity mm
  LOCAL PERS tooldata tWeldGun:=[TRUE,[[30.000,0.000,194.200],[0.9816272,0.0000000,0.1908090,0.0000000]],[2.000,[0.000,0.000,120.000],[1,0,0,0],0,0,0]];
  ! work object: the drawing origin in the robot base frame, mm
  LOCAL PERS wobjdata wobjTable:=[FALSE,TRUE,"",[[350.000,25.000,125.000],[1.0000000,0.0000000,0.0000000,0.0000000]],[[0,0,0],[1,0,0,0]]];
  LOCAL CONST jointtarget jHome:=[[0.0000,0.0000,0.0000,0.0000,30.0000,0.0000],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p1:=[[60.000,20.000,40.000],[0.2202814,-0.3213938,0.8630690,0.3213938],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p2:=[[60.000,50.000,10.000],[0.2202814,-0.3213938,0.8630690,0.3213938],[-1,1,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p3:=[[240.000,50.000,10.000],[0.2202814,-0.3213938,0.8630690,0.3213938],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p4:=[[240.000,20.000,40.000],[0.2202814,-0.3213938,0.8630690,0.3213938],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p5:=[[236.675,6.667,53.333],[0.2202814,-0.3213938,0.8630690,0.3213938],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p6:=[[233.350,-6.667,66.667],[0.2202814,-0.3213938,0.8630690,0.3213938],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p7:=[[230.025,-20.000,80.000],[0.2202814,-0.3213938,0.8630690,0.3213938],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p8:=[[226.701,-33.333,93.333],[0.2202814,-0.3213938,0.8630690,0.3213938],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p9:=[[223.376,-46.667,106.667],[0.2202814,-0.3213938,0.8630690,0.3213938],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p10:=[[220.051,-60.000,120.000],[0.2202814,-0.3213938,0.8630690,0.3213938],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p11:=[[216.726,-73.333,133.333],[0.2202814,-0.3213938,0.8630690,0.3213938],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p12:=[[213.401,-86.667,146.667],[0.2202814,-0.3213938,0.8630690,0.3213938],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p13:=[[210.076,-100.000,160.000],[0.2202814,-0.3213938,0.8630690,0.3213938],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p14:=[[280.000,60.000,160.000],[0.3884759,-0.1531993,-0.9081366,-0.0300724],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p15:=[[280.000,60.000,140.000],[0.3884759,-0.1531993,-0.9081366,-0.0300724],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p16:=[[280.000,60.000,120.000],[0.3884759,-0.1531993,-0.9081366,-0.0300724],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p17:=[[280.000,60.000,100.000],[0.3884759,-0.1531993,-0.9081366,-0.0300724],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p18:=[[280.000,60.000,80.000],[0.3884759,-0.1531993,-0.9081366,-0.0300724],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p19:=[[280.000,60.000,60.000],[0.3884759,-0.1531993,-0.9081366,-0.0300724],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p20:=[[280.000,60.000,40.000],[0.3884759,-0.1531993,-0.9081366,-0.0300724],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p21:=[[250.000,60.000,10.000],[0.3884759,-0.1531993,-0.9081366,-0.0300724],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p22:=[[250.000,240.000,10.000],[0.3884759,-0.1531993,-0.9081366,-0.0300724],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p23:=[[280.000,240.000,40.000],[0.3884759,-0.1531993,-0.9081366,-0.0300724],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p24:=[[280.000,240.000,59.583],[0.3884759,-0.1531993,-0.9081366,-0.0300724],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p25:=[[280.000,240.000,79.167],[0.3884759,-0.1531993,-0.9081366,-0.0300724],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p26:=[[280.000,240.000,98.750],[0.3884759,-0.1531993,-0.9081366,-0.0300724],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p27:=[[280.000,240.000,118.333],[0.3884759,-0.1531993,-0.9081366,-0.0300724],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p28:=[[243.447,293.824,53.824],[0.0714973,0.3830222,0.8375417,-0.3830222],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p29:=[[240.000,280.000,40.000],[0.0714973,0.3830222,0.8375417,-0.3830222],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p30:=[[240.000,250.000,10.000],[0.0714973,0.3830222,0.8375417,-0.3830222],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p31:=[[60.000,250.000,10.000],[0.0714973,0.3830222,0.8375417,-0.3830222],[0,-1,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p32:=[[60.000,280.000,40.000],[0.0714973,0.3830222,0.8375417,-0.3830222],[0,-1,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p33:=[[20.000,240.000,40.000],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,2,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p34:=[[50.000,240.000,10.000],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,2,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p35:=[[50.000,150.000,10.000],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,2,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p36:=[[50.000,60.000,10.000],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,2,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p37:=[[20.000,60.000,40.000],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,2,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p38:=[[20.000,60.000,59.583],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,2,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p39:=[[20.000,60.000,79.167],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,2,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p40:=[[20.000,60.000,98.750],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,2,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p41:=[[20.000,60.000,118.333],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,2,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p42:=[[20.000,60.000,137.917],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,2,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p43:=[[20.000,60.000,157.500],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,2,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p44:=[[20.000,60.000,177.083],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,2,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p45:=[[20.000,60.000,196.667],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,1,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p46:=[[20.000,60.000,216.250],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,1,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p47:=[[20.000,60.000,235.833],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,1,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p48:=[[20.000,60.000,255.417],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,1,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p49:=[[20.000,60.000,275.000],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,1,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p50:=[[20.000,60.000,294.583],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,1,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p51:=[[20.000,60.000,314.167],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,1,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p52:=[[20.000,60.000,333.750],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,1,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p53:=[[20.000,60.000,353.333],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,1,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p54:=[[20.000,60.000,372.917],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,1,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p55:=[[20.000,60.000,392.500],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,1,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p56:=[[20.000,60.000,412.083],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,1,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p57:=[[20.000,60.000,431.667],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,1,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p58:=[[20.000,60.000,451.250],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,1,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p59:=[[20.000,60.000,470.833],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,1,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p60:=[[20.000,60.000,490.417],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,1,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p61:=[[20.000,60.000,510.000],[0.3265056,0.6743797,0.6272114,0.2126311],[-2,1,1,6],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p62:=[[248.080,-25.000,510.000],[0.3255682,0.0000000,0.9455186,0.0000000],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p63:=[[260.359,-25.000,494.284],[0.3255682,0.0000000,0.9455186,0.0000000],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p64:=[[272.637,-25.000,478.568],[0.3255682,0.0000000,0.9455186,0.0000000],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p65:=[[284.916,-25.000,462.852],[0.3255682,0.0000000,0.9455186,0.0000000],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p66:=[[297.195,-25.000,447.135],[0.3255682,0.0000000,0.9455186,0.0000000],[0,0,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST speeddata sp1000:=[1000,500,5000,1000];
  LOCAL CONST speeddata sp200:=[200,500,5000,1000];
  LOCAL CONST speeddata sp8:=[8,500,5000,1000];
  LOCAL CONST speeddata sp180_6:=[180.6,500,5000,1000];
  ! the interrupt of the arc-established input's drop during a weld
  LOCAL VAR intnum arc_lost_int;

  PROC box_frame_fillets()
    TPWrite "cad2robot: box_frame_fillets";
    ConfJ \On;
    ConfL \On;
    ! arc output off before the first motion
    weld_off;
    ! home cell home position
    ! the first move, from wherever the robot stands, at the cell's first_move_speed_ratio
    VelSet 10, 5000;
    MoveAbsJ jHome\NoEOffs, sp1000, fine, tWeldGun;
    ! transit path 1 made by the planner
    ! programmed speeds
    VelSet 100, 5000;
    MoveJ p1, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! approach path 1 segment 1 DXF line 1365 layer 'WELD 1 0 0 200 0' LINE
    MoveL p2, sp200, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 180 A, 22.5 V
    weld_on 180, 22.5, 0;
    ! weld path 1 segment 2 DXF line 1389 layer 'WELD 0 180 22.5 8 0' LINE
    MoveL p3, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! escape path 1 segment 3 DXF line 1413 layer 'WELD 1 0 0 200 10' LINE
    MoveL p4, sp200, z10, tWeldGun\WObj:=wobjTable;
    ! transit path 2 made by the planner
    MoveJ p5, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 2 made by the planner
    MoveJ p6, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 2 made by the planner
    MoveJ p7, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 2 made by the planner
    MoveJ p8, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 2 made by the planner
    MoveJ p9, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 2 made by the planner
    MoveJ p10, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 2 made by the planner
    MoveJ p11, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 2 made by the planner
    MoveJ p12, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 2 made by the planner
    MoveJ p13, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 2 made by the planner
    MoveJ p14, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 2 made by the planner
    MoveJ p15, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 2 made by the planner
    MoveJ p16, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 2 made by the planner
    MoveJ p17, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 2 made by the planner
    MoveJ p18, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 2 made by the planner
    MoveJ p19, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 2 made by the planner
    MoveJ p20, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! approach path 2 segment 1 DXF line 1437 layer 'WELD 1 0 0 200 0' LINE
    MoveL p21, sp200, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 180 A, 22.5 V
    weld_on 180, 22.5, 0;
    ! weld path 2 segment 2 DXF line 1461 layer 'WELD 0 180 22.5 8 0' LINE
    MoveL p22, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! escape path 2 segment 3 DXF line 1485 layer 'WELD 1 0 0 200 10' LINE
    MoveL p23, sp180_6, z10, tWeldGun\WObj:=wobjTable;
    ! transit path 3 made by the planner
    MoveJ p24, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 3 made by the planner
    MoveJ p25, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 3 made by the planner
    MoveJ p26, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 3 made by the planner
    MoveJ p27, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 3 made by the planner
    MoveJ p28, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 3 made by the planner
    MoveJ p29, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! approach path 3 segment 1 DXF line 1557 layer 'WELD 1 0 0 200 0' LINE
    MoveL p30, sp200, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 200 A, 24 V, wire 9.5 m/min
    weld_on 200, 24, 9.5;
    ! weld path 3 segment 2 DXF line 1533 layer 'WELD 0 200 24 9.5 8 0' LINE
    MoveL p31, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! escape path 3 segment 3 DXF line 1509 layer 'WELD 1 0 0 200 10' LINE
    MoveL p32, sp200, z10, tWeldGun\WObj:=wobjTable;
    ! transit path 4 made by the planner
    MoveJ p33, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! approach path 4 segment 1 DXF line 1581 layer 'WELD 1 0 0 200 0' LINE
    MoveL p34, sp200, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 200 A, 24 V, wire 9.5 m/min
    weld_on 200, 24, 9.5;
    ! weld path 4 segment 2 DXF line 1605 layer 'WELD 0 200 24 9.5 8 0' LINE
    MoveL p35, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! weld path 4 segment 3 DXF line 1629 layer 'WELD 0 200 24 9.5 8 0' LINE
    MoveL p36, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! escape path 4 segment 4 DXF line 1653 layer 'WELD 1 0 0 200 10' LINE
    MoveL p37, sp200, z10, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p38, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p39, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p40, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p41, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p42, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p43, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p44, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p45, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p46, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p47, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p48, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p49, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p50, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p51, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p52, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p53, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p54, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p55, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p56, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p57, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p58, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p59, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p60, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p61, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p62, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p63, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p64, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p65, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit made by the planner
    MoveJ p66, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! home cell home position
    MoveAbsJ jHome\NoEOffs, sp1000, fine, tWeldGun;
  ERROR
    ! the arc goes out before the error stops the program
    weld_off;
    RAISE;
  ENDPROC

  LOCAL PROC weld_on(num current_a, num voltage_v, num wire_feed_m_min)
    ! current in A, voltage in V, wire feed in m/min (0 = the power source's own value)
    SetAO aoCurrent, current_a;
    SetAO aoVoltage, voltage_v;
    SetAO aoWireFeed, wire_feed_m_min;
    SetDO doArcOn, 1;
    ! stop with an error when the arc is not established within 2 s
    WaitDI diArcEst, 1\MaxTime:=2;
    ! from here on a drop of the arc-established input stops the weld
    IDelete arc_lost_int;
    CONNECT arc_lost_int WITH arc_lost;
    ISignalDI diArcEst, 0, arc_lost_int;
  ERROR
    ! the arc goes out before the error stops the program
    SetDO doArcOn, 0;
    RAISE;
  ENDPROC

  LOCAL PROC weld_off()
    IDelete arc_lost_int;
    SetDO doArcOn, 0;
  ENDPROC

  LOCAL TRAP arc_lost
    ! the arc was lost during a weld: robot and arc stop, the program ends
    StopMove;
    SetDO doArcOn, 0;
    IDelete arc_lost_int;
    TPWrite "cad2robot: arc lost during a weld, program ended";
    EXIT;
  ENDTRAP
ENDMODULE
