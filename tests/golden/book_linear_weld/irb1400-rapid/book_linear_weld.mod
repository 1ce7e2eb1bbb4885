MODULE MOD_book_linear_weld
  ! book_linear_weld from book_linear_weld.dxf, written by cad2robot for irb1400 (ABB IRC5 RAPID)
  ! work object: drawing origin; tool: tWeldGun
  ! cad2robot id a63be047
  ! torch tWeldGun: TCP in the flange (tool0) frame, mm; mass kg; centre of gravity mm
  PERS tooldata tWeldGun:=[TRUE,[[37.500,0.000,242.700],[0.9816272,0.0000000,0.1908090,0.0000000]],[2.000,[0.000,0.000,120.000],[1,0,0,0],0,0,0]];
  ! work object: the drawing origin in the robot base frame, mm
  PERS wobjdata wobjTable:=[FALSE,TRUE,"",[[750.000,-350.000,200.000],[1.0000000,0.0000000,0.0000000,0.0000000]],[[0,0,0],[1,0,0,0]]];
  CONST jointtarget jHome:=[[0.0000,0.0000,0.0000,0.0000,30.0000,0.0000],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  CONST robtarget p1:=[[50.000,100.000,60.000],[0.0691453,-0.6064449,0.7903344,-0.0530571],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  CONST robtarget p2:=[[50.000,100.000,10.000],[0.0691453,-0.6064449,0.7903344,-0.0530571],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  CONST robtarget p3:=[[250.000,100.000,10.000],[0.0691453,-0.6064449,0.7903344,-0.0530571],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  CONST robtarget p4:=[[250.000,100.000,60.000],[0.0691453,-0.6064449,0.7903344,-0.0530571],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  CONST speeddata sp1000:=[1000,500,5000,1000];
  CONST speeddata sp100:=[100,500,5000,1000];
  CONST speeddata sp10:=[10,500,5000,1000];

  PROC book_linear_weld()
    TPWrite "cad2robot: book_linear_weld";
    ConfJ \On;
    ConfL \On;
    ! arc output off before the first motion
    weld_off;
    ! home cell home position
    MoveAbsJ jHome\NoEOffs, sp1000, fine, tWeldGun;
    ! transit path 1 made by the planner
    MoveJ p1, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! approach path 1 segment 1 DXF line 1095 layer 'WELD 1 0 0 0 100 0' LINE
    MoveL p2, sp100, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 150 A, 21.3 V
    weld_on 150, 21.3, 0;
    ! weld path 1 segment 2 DXF line 1119 layer 'WELD 0 150.0 21.3 10 0' LINE
    MoveL p3, sp10, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! escape path 1 segment 3 DXF line 1143 layer 'WELD 1 0 0 0 100 50' LINE
    MoveL p4, sp100, z50, tWeldGun\WObj:=wobjTable;
    ! home cell home position
    MoveAbsJ jHome\NoEOffs, sp1000, fine, tWeldGun;
  ERROR
    ! the arc goes out before the error stops the program
    weld_off;
    RAISE;
  ENDPROC

  PROC weld_on(num current_a, num voltage_v, num wire_feed_m_min)
    ! current in A, voltage in V, wire feed in m/min (0 = set on the power source)
    SetAO aoCurrent, current_a;
    SetAO aoVoltage, voltage_v;
    IF wire_feed_m_min > 0 SetAO aoWireFeed, wire_feed_m_min;
    SetDO doArcOn, 1;
    ! stop with an error when the arc is not established within 2 s
    WaitDI diArcEst, 1\MaxTime:=2;
  ENDPROC

  PROC weld_off()
    SetDO doArcOn, 0;
  ENDPROC
ENDMODULE
