<!DOCTYPE CurveSetXML>
<curve_set image_width="512" image_height="512" nb_curves="5" >
 <curve nb_control_points="10" nb_left_colors="2" nb_right_colors="4" nb_blur_points="2" lifetime="40" >
  <control_points_set>
   <control_point x="510" y="146" />
   <control_point x="491.0244163935432" y="121.3317413116062" />
   <control_point x="474.1359873026156" y="101.4516751749939" />
   <control_point x="444" y="90" />
   <control_point x="366.2727081590234" y="60.46362910042888" />
   <control_point x="368.4284063470112" y="67.51865797643046" />
   <control_point x="312" y="20" />
   <control_point x="308.9403552075318" y="17.4234570168689" />
   <control_point x="311.8805700005813" y="20.02985749985467" />
   <control_point x="308" y="21" />
  </control_points_set>
  <left_colors_set>
   <left_color G="8" R="2" globalID="0" B="5" />
   <left_color G="2" R="2" globalID="30" B="1" />
  </left_colors_set>
  <right_colors_set>
   <right_color G="136" R="129" globalID="0" B="132" />
   <right_color G="179" R="168" globalID="3" B="187" />
   <right_color G="140" R="120" globalID="19" B="157" />
   <right_color G="196" R="192" globalID="30" B="206" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="0" globalID="0" />
   <best_scale value="0" globalID="30" />
  </blur_points_set>
 </curve>
 <curve nb_control_points="4" nb_left_colors="2" nb_right_colors="2" nb_blur_points="2" lifetime="40" >
  <control_points_set>
   <control_point x="308" y="21" />
   <control_point x="300.5104245790633" y="28.48957542093666" />
   <control_point x="302.5229710096559" y="38.09188403862345" />
   <control_point x="305" y="48" />
  </control_points_set>
  <left_colors_set>
   <left_color G="10" R="2" globalID="0" B="8" />
   <left_color G="2" R="1" globalID="10" B="1" />
  </left_colors_set>
  <right_colors_set>
   <right_color G="183" R="169" globalID="0" B="200" />
   <right_color G="161" R="151" globalID="10" B="166" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="0" globalID="0" />
   <best_scale value="0" globalID="10" />
  </blur_points_set>
 </curve>
 <curve nb_control_points="7" nb_left_colors="4" nb_right_colors="3" nb_blur_points="2" lifetime="40" >
  <control_points_set>
   <control_point x="305" y="48" />
   <control_point x="309.9841265438024" y="72.92063271901168" />
   <control_point x="315.8411692104947" y="91.69631536180654" />
   <control_point x="333" y="111" />
   <control_point x="336.1318411707451" y="114.5233213170882" />
   <control_point x="339.6666666666667" y="117.6666666666667" />
   <control_point x="343" y="121" />
  </control_points_set>
  <left_colors_set>
   <left_color G="2" R="1" globalID="0" B="1" />
   <left_color G="1" R="5" globalID="16" B="2" />
   <left_color G="163" R="151" globalID="18" B="169" />
   <left_color G="146" R="130" globalID="20" B="151" />
  </left_colors_set>
  <right_colors_set>
   <right_color G="161" R="151" globalID="0" B="166" />
   <right_color G="99" R="91" globalID="16" B="99" />
   <right_color G="144" R="134" globalID="20" B="150" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="0" globalID="0" />
   <best_scale value="0" globalID="20" />
  </blur_points_set>
 </curve>
 <curve nb_control_points="4" nb_left_colors="3" nb_right_colors="2" nb_blur_points="2" lifetime="40" >
  <control_points_set>
   <control_point x="308" y="21" />
   <control_point x="311.4690503276592" y="44.1270021843942" />
   <control_point x="317.9321862374883" y="57.86437247497656" />
   <control_point x="328.5" y="79" />
  </control_points_set>
  <left_colors_set>
   <left_color G="30" R="3" globalID="0" B="24" />
   <left_color G="202" R="197" globalID="1" B="212" />
   <left_color G="179" R="169" globalID="10" B="186" />
  </left_colors_set>
  <right_colors_set>
   <right_color G="146" R="112" globalID="0" B="164" />
   <right_color G="165" R="152" globalID="10" B="174" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="0" globalID="0" />
   <best_scale value="0" globalID="10" />
  </blur_points_set>
 </curve>
 <curve nb_control_points="10" nb_left_colors="2" nb_right_colors="2" nb_blur_points="2" lifetime="13" >
  <control_points_set>
   <control_point x="323" y="39" />
   <control_point x="333.7700362845754" y="44.38501814228766" />
   <control_point x="328.1360808677409" y="54.36288231397563" />
   <control_point x="331" y="62" />
   <control_point x="332.4044937663535" y="65.74531671027617" />
   <control_point x="345.1506500082211" y="75.94104535323453" />
   <control_point x="349" y="78" />
   <control_point x="353.2847031906122" y="80.29181798567626" />
   <control_point x="358" y="81.66666666666669" />
   <control_point x="362.5" y="83.5" />
  </control_points_set>
  <left_colors_set>
   <left_color G="154" R="139" globalID="0" B="159" />
   <left_color G="168" R="160" globalID="30" B="173" />
  </left_colors_set>
  <right_colors_set>
   <right_color G="160" R="149" globalID="0" B="165" />
   <right_color G="172" R="166" globalID="30" B="178" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="1" globalID="0" />
   <best_scale value="2" globalID="30" />
  </blur_points_set>
 </curve>
</curve_set>
