%%%
  VERSION:1
  LANGUAGE:ENGLISH
%%%

MODULE MOD_tube_9ap
  ! tube_frame from tube_frame.stl, written by cad2robot for irb1400 (ABB S4C+ RAPID)
  ! work object: drawing origin; tool: tWeldGun
  ! cad2robot id 3402f789
  ! torch tWeldGun: TCP in the flange (tool0) frame, mm; mass kg; centre of gravity mm
  LOCAL PERS tooldata tWeldGun:=[TRUE,[[37.500,0.000,242.700],[0.9816272,0.0000000,0.1908090,0.0000000]],[2.000,[0.000,0.000,120.000],[1,0,0,0],0,0,0]];
  ! work object: the drawing origin in the robot base frame, mm
  LOCAL PERS wobjdata wobjTable:=[FALSE,TRUE,"",[[750.000,-350.000,200.000],[1.0000000,0.0000000,0.0000000,0.0000000]],[[0,0,0],[1,0,0,0]]];
  LOCAL CONST jointtarget jHome:=[[0.0000,0.0000,0.0000,0.0000,30.0000,0.0000],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p1:=[[-70.000,17.570,120.000],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p2:=[[-57.470,20.695,107.470],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p3:=[[-44.939,23.819,94.939],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p4:=[[-32.409,26.944,82.409],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p5:=[[-19.879,30.068,69.879],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p6:=[[-7.349,33.193,57.349],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p7:=[[5.182,36.318,44.818],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p8:=[[40.000,45.000,10.000],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p9:=[[40.000,75.000,10.000],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p10:=[[5.182,66.318,44.818],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p11:=[[5.182,216.318,44.818],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,1,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p12:=[[40.000,225.000,10.000],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,1,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p13:=[[40.000,255.000,10.000],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,1,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p14:=[[5.182,246.318,44.818],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,1,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p15:=[[-7.349,243.193,57.349],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,1,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p16:=[[-19.879,240.068,69.879],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,1,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p17:=[[-32.409,236.944,82.409],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p18:=[[-44.939,233.819,94.939],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p19:=[[-57.470,230.695,107.470],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p20:=[[-70.000,227.570,120.000],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p21:=[[17.570,-70.000,120.000],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p22:=[[20.695,-57.470,107.470],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p23:=[[23.819,-44.939,94.939],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p24:=[[26.944,-32.409,82.409],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p25:=[[30.068,-19.879,69.879],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p26:=[[33.193,-7.349,57.349],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p27:=[[36.318,5.182,44.818],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p28:=[[45.000,40.000,10.000],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p29:=[[75.000,40.000,10.000],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p30:=[[66.318,5.182,44.818],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p31:=[[63.193,-7.349,57.349],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p32:=[[60.068,-19.879,69.879],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p33:=[[56.944,-32.409,82.409],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p34:=[[53.819,-44.939,94.939],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p35:=[[50.695,-57.470,107.470],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p36:=[[47.570,-70.000,120.000],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p37:=[[17.570,190.000,120.000],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p38:=[[20.695,177.470,107.470],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p39:=[[23.819,164.939,94.939],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p40:=[[26.944,152.409,82.409],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p41:=[[30.068,139.879,69.879],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p42:=[[33.193,127.349,57.349],[0.0805214,-0.0333531,0.9203639,-0.3812272],[-1,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p43:=[[36.318,114.818,44.818],[0.0805214,-0.0333531,0.9203639,-0.3812272],[-1,-2,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p44:=[[45.000,80.000,10.000],[0.0805214,-0.0333531,0.9203639,-0.3812272],[-1,-2,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p45:=[[75.000,80.000,10.000],[0.0805214,-0.0333531,0.9203639,-0.3812272],[-1,-2,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p46:=[[66.318,114.818,44.818],[0.0805214,-0.0333531,0.9203639,-0.3812272],[-1,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p47:=[[36.318,185.182,44.818],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p48:=[[45.000,220.000,10.000],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p49:=[[75.000,220.000,10.000],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p50:=[[66.318,185.182,44.818],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p51:=[[63.193,172.651,57.349],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p52:=[[60.068,160.121,69.879],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p53:=[[56.944,147.591,82.409],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p54:=[[53.819,135.061,94.939],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p55:=[[50.695,122.530,107.470],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p56:=[[47.570,110.000,120.000],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p57:=[[17.570,370.000,120.000],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p58:=[[20.695,357.470,107.470],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p59:=[[23.819,344.939,94.939],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p60:=[[26.944,332.409,82.409],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p61:=[[30.068,319.879,69.879],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p62:=[[33.193,307.349,57.349],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p63:=[[36.318,294.818,44.818],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p64:=[[45.000,260.000,10.000],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p65:=[[75.000,260.000,10.000],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p66:=[[66.318,294.818,44.818],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p67:=[[63.193,307.349,57.349],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p68:=[[60.068,319.879,69.879],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p69:=[[56.944,332.409,82.409],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p70:=[[53.819,344.939,94.939],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p71:=[[50.695,357.470,107.470],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p72:=[[47.570,370.000,120.000],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p73:=[[190.000,17.570,120.000],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p74:=[[177.470,20.695,107.470],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p75:=[[164.939,23.819,94.939],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p76:=[[152.409,26.944,82.409],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p77:=[[139.879,30.068,69.879],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p78:=[[127.349,33.193,57.349],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p79:=[[114.818,36.318,44.818],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p80:=[[80.000,45.000,10.000],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p81:=[[80.000,75.000,10.000],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p82:=[[114.818,66.318,44.818],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p83:=[[114.818,216.318,44.818],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p84:=[[80.000,225.000,10.000],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p85:=[[80.000,255.000,10.000],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p86:=[[114.818,246.318,44.818],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p87:=[[185.182,36.318,44.818],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p88:=[[220.000,45.000,10.000],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p89:=[[220.000,75.000,10.000],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p90:=[[185.182,66.318,44.818],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p91:=[[185.182,216.318,44.818],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,1,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p92:=[[220.000,225.000,10.000],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,1,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p93:=[[220.000,255.000,10.000],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,1,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p94:=[[185.182,246.318,44.818],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,1,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p95:=[[172.651,243.193,57.349],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,1,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p96:=[[160.121,240.068,69.879],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,1,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p97:=[[147.591,236.944,82.409],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,1,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p98:=[[135.061,233.819,94.939],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,1,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p99:=[[122.530,230.695,107.470],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p100:=[[110.000,227.570,120.000],[0.3265056,-0.6743797,0.6272114,-0.2126311],[-1,0,1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p101:=[[197.570,-70.000,120.000],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p102:=[[200.695,-57.470,107.470],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p103:=[[203.819,-44.939,94.939],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p104:=[[206.944,-32.409,82.409],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p105:=[[210.068,-19.879,69.879],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p106:=[[213.193,-7.349,57.349],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p107:=[[216.318,5.182,44.818],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p108:=[[225.000,40.000,10.000],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p109:=[[255.000,40.000,10.000],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p110:=[[246.318,5.182,44.818],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p111:=[[242.849,-8.727,58.727],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p112:=[[239.381,-22.636,72.636],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p113:=[[235.912,-36.545,86.545],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p114:=[[232.444,-50.455,100.455],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p115:=[[228.975,-64.364,114.364],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p116:=[[225.507,-78.273,128.273],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p117:=[[222.039,-92.182,142.182],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p118:=[[218.570,-106.091,156.091],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p119:=[[215.102,-120.000,170.000],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,3,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p120:=[[185.102,240.000,170.000],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p121:=[[188.570,226.091,156.091],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p122:=[[192.039,212.182,142.182],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p123:=[[195.507,198.273,128.273],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p124:=[[198.975,184.364,114.364],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p125:=[[202.444,170.455,100.455],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p126:=[[205.912,156.545,86.545],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p127:=[[209.381,142.636,72.636],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p128:=[[212.849,128.727,58.727],[0.0805214,-0.0333531,0.9203639,-0.3812272],[-1,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p129:=[[216.318,114.818,44.818],[0.0805214,-0.0333531,0.9203639,-0.3812272],[-1,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p130:=[[225.000,80.000,10.000],[0.0805214,-0.0333531,0.9203639,-0.3812272],[-1,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p131:=[[255.000,80.000,10.000],[0.0805214,-0.0333531,0.9203639,-0.3812272],[-1,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p132:=[[246.318,114.818,44.818],[0.0805214,-0.0333531,0.9203639,-0.3812272],[-1,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p133:=[[243.193,127.349,57.349],[0.0805214,-0.0333531,0.9203639,-0.3812272],[-1,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p134:=[[240.068,139.879,69.879],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p135:=[[236.944,152.409,82.409],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p136:=[[233.819,164.939,94.939],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p137:=[[230.695,177.470,107.470],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p138:=[[227.570,190.000,120.000],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p139:=[[197.570,110.000,120.000],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p140:=[[200.695,122.530,107.470],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p141:=[[203.819,135.061,94.939],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p142:=[[206.944,147.591,82.409],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p143:=[[210.068,160.121,69.879],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p144:=[[213.193,172.651,57.349],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p145:=[[216.318,185.182,44.818],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p146:=[[225.000,220.000,10.000],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p147:=[[255.000,220.000,10.000],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p148:=[[246.318,185.182,44.818],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p149:=[[242.957,171.706,58.294],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p150:=[[239.597,158.231,71.769],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p151:=[[236.237,144.755,85.245],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p152:=[[232.876,131.280,98.720],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p153:=[[229.516,117.804,112.196],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p154:=[[226.156,104.329,125.671],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p155:=[[222.795,90.853,139.147],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p156:=[[219.435,77.378,152.622],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p157:=[[216.075,63.902,166.098],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p158:=[[212.714,50.427,179.573],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p159:=[[209.354,36.951,193.049],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p160:=[[205.994,23.476,206.524],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p161:=[[202.634,10.000,220.000],[0.0805214,0.0333531,0.9203639,0.3812272],[-1,0,-1,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p162:=[[172.634,470.000,220.000],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p163:=[[175.994,456.524,206.524],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p164:=[[179.354,443.049,193.049],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p165:=[[182.714,429.573,179.573],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p166:=[[186.075,416.098,166.098],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p167:=[[189.435,402.622,152.622],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p168:=[[192.795,389.147,139.147],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p169:=[[196.156,375.671,125.671],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p170:=[[199.516,362.196,112.196],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p171:=[[202.876,348.720,98.720],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p172:=[[206.237,335.245,85.245],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p173:=[[209.597,321.769,71.769],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p174:=[[212.957,308.294,58.294],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p175:=[[216.318,294.818,44.818],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p176:=[[225.000,260.000,10.000],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p177:=[[255.000,260.000,10.000],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p178:=[[246.318,294.818,44.818],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p179:=[[243.193,307.349,57.349],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p180:=[[240.068,319.879,69.879],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-2,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p181:=[[236.944,332.409,82.409],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p182:=[[233.819,344.939,94.939],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p183:=[[230.695,357.470,107.470],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p184:=[[227.570,370.000,120.000],[0.0805214,-0.0333531,0.9203639,-0.3812272],[0,-1,0,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p185:=[[294.818,36.318,120.000],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p186:=[[294.818,36.318,101.205],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p187:=[[294.818,36.318,82.409],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p188:=[[294.818,36.318,63.614],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p189:=[[294.818,36.318,44.818],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p190:=[[260.000,45.000,10.000],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p191:=[[260.000,75.000,10.000],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p192:=[[294.818,66.318,44.818],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p193:=[[294.818,216.318,44.818],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p194:=[[260.000,225.000,10.000],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p195:=[[260.000,255.000,10.000],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST robtarget p196:=[[294.818,246.318,44.818],[0.2126311,0.6272114,-0.6743797,-0.3265056],[-1,0,-2,0],[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]];
  LOCAL CONST speeddata sp1000:=[1000,500,5000,1000];
  LOCAL CONST speeddata sp50:=[50,500,5000,1000];
  LOCAL CONST speeddata sp8:=[8,500,5000,1000];
  ! the interrupt of the arc-established input's drop during a weld
  LOCAL VAR intnum arc_lost_int;

  PROC tube_9ap()
    TPWrite "cad2robot: tube_frame";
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
    ! transit path 1 made by the planner
    MoveJ p2, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 1 made by the planner
    MoveJ p3, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 1 made by the planner
    MoveJ p4, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 1 made by the planner
    MoveJ p5, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 1 made by the planner
    MoveJ p6, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 1 made by the planner
    MoveJ p7, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! generated_approach path 1 made by the planner
    MoveL p8, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 180 A, 22.5 V
    weld_on 180, 22.5, 0;
    ! weld path 1 segment 1 layer 'WELD 0 180 22.5 8 0' seam 1
    MoveL p9, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! generated_retract path 1 made by the planner
    MoveL p10, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 2 made by the planner
    MoveJ p11, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! generated_approach path 2 made by the planner
    MoveL p12, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 180 A, 22.5 V
    weld_on 180, 22.5, 0;
    ! weld path 2 segment 1 layer 'WELD 0 180 22.5 8 0' seam 2
    MoveL p13, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! generated_retract path 2 made by the planner
    MoveL p14, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 3 made by the planner
    MoveJ p15, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 3 made by the planner
    MoveJ p16, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 3 made by the planner
    MoveJ p17, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 3 made by the planner
    MoveJ p18, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 3 made by the planner
    MoveJ p19, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 3 made by the planner
    MoveJ p20, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 3 made by the planner
    MoveJ p21, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 3 made by the planner
    MoveJ p22, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 3 made by the planner
    MoveJ p23, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 3 made by the planner
    MoveJ p24, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 3 made by the planner
    MoveJ p25, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 3 made by the planner
    MoveJ p26, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 3 made by the planner
    MoveJ p27, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! generated_approach path 3 made by the planner
    MoveL p28, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 180 A, 22.5 V
    weld_on 180, 22.5, 0;
    ! weld path 3 segment 1 layer 'WELD 0 180 22.5 8 0' seam 3
    MoveL p29, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! generated_retract path 3 made by the planner
    MoveL p30, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 4 made by the planner
    MoveJ p31, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 4 made by the planner
    MoveJ p32, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 4 made by the planner
    MoveJ p33, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 4 made by the planner
    MoveJ p34, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 4 made by the planner
    MoveJ p35, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 4 made by the planner
    MoveJ p36, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 4 made by the planner
    MoveJ p37, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 4 made by the planner
    MoveJ p38, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 4 made by the planner
    MoveJ p39, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 4 made by the planner
    MoveJ p40, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 4 made by the planner
    MoveJ p41, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 4 made by the planner
    MoveJ p42, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 4 made by the planner
    MoveJ p43, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! generated_approach path 4 made by the planner
    MoveL p44, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 180 A, 22.5 V
    weld_on 180, 22.5, 0;
    ! weld path 4 segment 1 layer 'WELD 0 180 22.5 8 0' seam 4
    MoveL p45, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! generated_retract path 4 made by the planner
    MoveL p46, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 5 made by the planner
    MoveJ p47, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! generated_approach path 5 made by the planner
    MoveL p48, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 180 A, 22.5 V
    weld_on 180, 22.5, 0;
    ! weld path 5 segment 1 layer 'WELD 0 180 22.5 8 0' seam 5
    MoveL p49, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! generated_retract path 5 made by the planner
    MoveL p50, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 6 made by the planner
    MoveJ p51, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 6 made by the planner
    MoveJ p52, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 6 made by the planner
    MoveJ p53, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 6 made by the planner
    MoveJ p54, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 6 made by the planner
    MoveJ p55, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 6 made by the planner
    MoveJ p56, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 6 made by the planner
    MoveJ p57, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 6 made by the planner
    MoveJ p58, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 6 made by the planner
    MoveJ p59, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 6 made by the planner
    MoveJ p60, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 6 made by the planner
    MoveJ p61, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 6 made by the planner
    MoveJ p62, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 6 made by the planner
    MoveJ p63, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! generated_approach path 6 made by the planner
    MoveL p64, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 180 A, 22.5 V
    weld_on 180, 22.5, 0;
    ! weld path 6 segment 1 layer 'WELD 0 180 22.5 8 0' seam 6
    MoveL p65, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! generated_retract path 6 made by the planner
    MoveL p66, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 7 made by the planner
    MoveJ p67, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 7 made by the planner
    MoveJ p68, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 7 made by the planner
    MoveJ p69, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 7 made by the planner
    MoveJ p70, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 7 made by the planner
    MoveJ p71, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 7 made by the planner
    MoveJ p72, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 7 made by the planner
    MoveJ p73, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 7 made by the planner
    MoveJ p74, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 7 made by the planner
    MoveJ p75, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 7 made by the planner
    MoveJ p76, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 7 made by the planner
    MoveJ p77, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 7 made by the planner
    MoveJ p78, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 7 made by the planner
    MoveJ p79, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! generated_approach path 7 made by the planner
    MoveL p80, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 180 A, 22.5 V
    weld_on 180, 22.5, 0;
    ! weld path 7 segment 1 layer 'WELD 0 180 22.5 8 0' seam 7
    MoveL p81, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! generated_retract path 7 made by the planner
    MoveL p82, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 8 made by the planner
    MoveJ p83, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! generated_approach path 8 made by the planner
    MoveL p84, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 180 A, 22.5 V
    weld_on 180, 22.5, 0;
    ! weld path 8 segment 1 layer 'WELD 0 180 22.5 8 0' seam 8
    MoveL p85, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! generated_retract path 8 made by the planner
    MoveL p86, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 9 made by the planner
    MoveJ p87, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! generated_approach path 9 made by the planner
    MoveL p88, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 180 A, 22.5 V
    weld_on 180, 22.5, 0;
    ! weld path 9 segment 1 layer 'WELD 0 180 22.5 8 0' seam 9
    MoveL p89, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! generated_retract path 9 made by the planner
    MoveL p90, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 10 made by the planner
    MoveJ p91, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! generated_approach path 10 made by the planner
    MoveL p92, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 180 A, 22.5 V
    weld_on 180, 22.5, 0;
    ! weld path 10 segment 1 layer 'WELD 0 180 22.5 8 0' seam 10
    MoveL p93, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! generated_retract path 10 made by the planner
    MoveL p94, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 11 made by the planner
    MoveJ p95, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 11 made by the planner
    MoveJ p96, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 11 made by the planner
    MoveJ p97, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 11 made by the planner
    MoveJ p98, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 11 made by the planner
    MoveJ p99, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 11 made by the planner
    MoveJ p100, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 11 made by the planner
    MoveJ p101, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 11 made by the planner
    MoveJ p102, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 11 made by the planner
    MoveJ p103, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 11 made by the planner
    MoveJ p104, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 11 made by the planner
    MoveJ p105, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 11 made by the planner
    MoveJ p106, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 11 made by the planner
    MoveJ p107, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! generated_approach path 11 made by the planner
    MoveL p108, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 180 A, 22.5 V
    weld_on 180, 22.5, 0;
    ! weld path 11 segment 1 layer 'WELD 0 180 22.5 8 0' seam 11
    MoveL p109, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! generated_retract path 11 made by the planner
    MoveL p110, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 12 made by the planner
    MoveJ p111, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 12 made by the planner
    MoveJ p112, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 12 made by the planner
    MoveJ p113, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 12 made by the planner
    MoveJ p114, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 12 made by the planner
    MoveJ p115, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 12 made by the planner
    MoveJ p116, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 12 made by the planner
    MoveJ p117, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 12 made by the planner
    MoveJ p118, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 12 made by the planner
    MoveJ p119, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 12 made by the planner
    MoveJ p120, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 12 made by the planner
    MoveJ p121, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 12 made by the planner
    MoveJ p122, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 12 made by the planner
    MoveJ p123, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 12 made by the planner
    MoveJ p124, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 12 made by the planner
    MoveJ p125, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 12 made by the planner
    MoveJ p126, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 12 made by the planner
    MoveJ p127, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 12 made by the planner
    MoveJ p128, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 12 made by the planner
    MoveJ p129, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! generated_approach path 12 made by the planner
    MoveL p130, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 180 A, 22.5 V
    weld_on 180, 22.5, 0;
    ! weld path 12 segment 1 layer 'WELD 0 180 22.5 8 0' seam 12
    MoveL p131, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! generated_retract path 12 made by the planner
    MoveL p132, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 13 made by the planner
    MoveJ p133, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 13 made by the planner
    MoveJ p134, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 13 made by the planner
    MoveJ p135, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 13 made by the planner
    MoveJ p136, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 13 made by the planner
    MoveJ p137, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 13 made by the planner
    MoveJ p138, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 13 made by the planner
    MoveJ p139, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 13 made by the planner
    MoveJ p140, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 13 made by the planner
    MoveJ p141, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 13 made by the planner
    MoveJ p142, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 13 made by the planner
    MoveJ p143, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 13 made by the planner
    MoveJ p144, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 13 made by the planner
    MoveJ p145, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! generated_approach path 13 made by the planner
    MoveL p146, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 180 A, 22.5 V
    weld_on 180, 22.5, 0;
    ! weld path 13 segment 1 layer 'WELD 0 180 22.5 8 0' seam 13
    MoveL p147, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! generated_retract path 13 made by the planner
    MoveL p148, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p149, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p150, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p151, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p152, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p153, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p154, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p155, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p156, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p157, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p158, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p159, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p160, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p161, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p162, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p163, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p164, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p165, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p166, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p167, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p168, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p169, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p170, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p171, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p172, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p173, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p174, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 14 made by the planner
    MoveJ p175, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! generated_approach path 14 made by the planner
    MoveL p176, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 180 A, 22.5 V
    weld_on 180, 22.5, 0;
    ! weld path 14 segment 1 layer 'WELD 0 180 22.5 8 0' seam 14
    MoveL p177, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! generated_retract path 14 made by the planner
    MoveL p178, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 15 made by the planner
    MoveJ p179, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 15 made by the planner
    MoveJ p180, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 15 made by the planner
    MoveJ p181, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 15 made by the planner
    MoveJ p182, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 15 made by the planner
    MoveJ p183, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 15 made by the planner
    MoveJ p184, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 15 made by the planner
    MoveJ p185, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 15 made by the planner
    MoveJ p186, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 15 made by the planner
    MoveJ p187, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 15 made by the planner
    MoveJ p188, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 15 made by the planner
    MoveJ p189, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! generated_approach path 15 made by the planner
    MoveL p190, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 180 A, 22.5 V
    weld_on 180, 22.5, 0;
    ! weld path 15 segment 1 layer 'WELD 0 180 22.5 8 0' seam 15
    MoveL p191, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! generated_retract path 15 made by the planner
    MoveL p192, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! transit path 16 made by the planner
    MoveJ p193, sp1000, fine, tWeldGun\WObj:=wobjTable;
    ! generated_approach path 16 made by the planner
    MoveL p194, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! arc on: 180 A, 22.5 V
    weld_on 180, 22.5, 0;
    ! weld path 16 segment 1 layer 'WELD 0 180 22.5 8 0' seam 16
    MoveL p195, sp8, fine, tWeldGun\WObj:=wobjTable;
    ! arc off
    weld_off;
    ! generated_retract path 16 made by the planner
    MoveL p196, sp50, fine, tWeldGun\WObj:=wobjTable;
    ! home cell home position
    MoveAbsJ jHome\NoEOffs, sp1000, fine, tWeldGun;
  ERROR
    ! the arc goes out before the error stops the program
    weld_off;
    RAISE;
  ENDPROC

  PROC main()
    tube_9ap;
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
