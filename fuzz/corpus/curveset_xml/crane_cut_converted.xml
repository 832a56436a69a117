<!DOCTYPE CurveSetXML>
<curve_set image_width="1024" image_height="1024" nb_curves="3">
 <curve nb_control_points="7" nb_left_colors="0" nb_right_colors="2" nb_blur_points="2" lifetime="32">
  <control_points_set>
   <control_point x="391" y="435.9226" />
   <control_point x="389.9567" y="449.3492" />
   <control_point x="396.6248" y="466.6406" />
   <control_point x="404.0092" y="479.2164" />
   <control_point x="404.6478" y="480.3034" />
   <control_point x="406.4476" y="484.1817" />
   <control_point x="406.0757" y="484.9032" />
  </control_points_set>
  <left_colors_set boundary="Neumann" />
  <right_colors_set>
   <right_color G="0" R="0" globalID="0" B="0" />
   <right_color G="0" R="0" globalID="20" B="0" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="0" globalID="0" />
   <best_scale value="0" globalID="20" />
  </blur_points_set>
 </curve>
 <curve nb_control_points="28" nb_left_colors="2" nb_right_colors="0" nb_blur_points="2" lifetime="32">
  <control_points_set>
   <control_point x="391" y="435.9226" />
   <control_point x="393.2399" y="445.7372" />
   <control_point x="398.1358" y="452.9496" />
   <control_point x="403.9878" y="461.4158" />
   <control_point x="411.3246" y="472.0295" />
   <control_point x="423.2458" y="481.8966" />
   <control_point x="427.0592" y="483.7237" />
   <control_point x="430.216" y="485.2361" />
   <control_point x="433.3571" y="487.7343" />
   <control_point x="443.4595" y="486.4518" />
   <control_point x="447.47" y="485.9425" />
   <control_point x="450.7667" y="484.8915" />
   <control_point x="455.3343" y="484.6944" />
   <control_point x="457.7031" y="484.5922" />
   <control_point x="460.5584" y="484.2484" />
   <control_point x="464.1831" y="484.9349" />
   <control_point x="466.5125" y="485.3762" />
   <control_point x="469.3825" y="486.0643" />
   <control_point x="472.5773" y="487.9089" />
   <control_point x="475.7769" y="489.7561" />
   <control_point x="478.5091" y="492.4991" />
   <control_point x="480.5484" y="495.5069" />
   <control_point x="482.622" y="498.5648" />
   <control_point x="484.026" y="500.5106" />
   <control_point x="485.3476" y="506.3291" />
   <control_point x="486.2247" y="510.1898" />
   <control_point x="486.4098" y="513.3623" />
   <control_point x="483.7081" y="517.52" />
  </control_points_set>
  <left_colors_set>
   <left_color G="0" R="0" globalID="0" B="0" />
   <left_color G="0" R="0" globalID="90" B="0" />
  </left_colors_set>
  <right_colors_set boundary="Neumann" />
  <blur_points_set>
   <best_scale value="0" globalID="0" />
   <best_scale value="0" globalID="90" />
  </blur_points_set>
 </curve>
 <curve nb_control_points="7" nb_left_colors="2" nb_right_colors="2" nb_blur_points="2" lifetime="32">
  <control_points_set>
   <control_point x="424.042" y="492.8416" />
   <control_point x="440.1137" y="492.5713" />
   <control_point x="447.7552" y="483.8762" />
   <control_point x="465.1487" y="489.4244" />
   <control_point x="478.0168" y="493.5293" />
   <control_point x="481.2751" y="503.3761" />
   <control_point x="483.7081" y="517.52" />
  </control_points_set>
  <left_colors_set>
   <left_color G="255" R="255" globalID="0" B="255" />
   <left_color G="255" R="255" globalID="20" B="255" />
  </left_colors_set>
  <right_colors_set>
   <right_color G="0" R="0" globalID="0" B="0" />
   <right_color G="0" R="0" globalID="20" B="0" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="0" globalID="0" />
   <best_scale value="0" globalID="20" />
  </blur_points_set>
 </curve>
</curve_set>
