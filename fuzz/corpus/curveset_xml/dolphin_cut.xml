<!DOCTYPE CurveSetXML>
<curve_set image_width="946" image_height="633" nb_curves="3" >
 <curve nb_control_points="4" nb_left_colors="2" nb_right_colors="2" nb_blur_points="2" lifetime="40" >
  <control_points_set>
   <control_point x="215" y="1.000000000000011" />
   <control_point x="215.9701425001453" y="4.880570000581314" />
   <control_point x="215.0298574998547" y="1.119429999418649" />
   <control_point x="216" y="5.000000000000004" />
  </control_points_set>
  <left_colors_set>
   <left_color G="126" R="219" globalID="0" B="1" />
   <left_color G="127" R="220" globalID="10" B="0" />
  </left_colors_set>
  <right_colors_set>
   <right_color G="120" R="216" globalID="0" B="2" />
   <right_color G="120" R="216" globalID="10" B="2" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="1" globalID="0" />
   <best_scale value="1" globalID="10" />
  </blur_points_set>
 </curve>
 <curve nb_control_points="4" nb_left_colors="2" nb_right_colors="2" nb_blur_points="2" lifetime="27" >
  <control_points_set>
   <control_point x="251" y="1.000000000000011" />
   <control_point x="252.1054092553389" y="15.37032031940624" />
   <control_point x="247.7836297864422" y="12.94590744661053" />
   <control_point x="256" y="15.00000000000001" />
  </control_points_set>
  <left_colors_set>
   <left_color G="123" R="212" globalID="0" B="2" />
   <left_color G="130" R="217" globalID="10" B="2" />
  </left_colors_set>
  <right_colors_set>
   <right_color G="143" R="223" globalID="0" B="6" />
   <right_color G="139" R="219" globalID="10" B="2" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="2" globalID="0" />
   <best_scale value="1" globalID="10" />
  </blur_points_set>
 </curve>
 <curve nb_control_points="4" nb_left_colors="2" nb_right_colors="2" nb_blur_points="2" lifetime="27" >
  <control_points_set>
   <control_point x="258" y="1.000000000000011" />
   <control_point x="259.8719996329246" y="19.71999632924574" />
   <control_point x="260.9184775534193" y="16.32608978632283" />
   <control_point x="258" y="28" />
  </control_points_set>
  <left_colors_set>
   <left_color G="143" R="223" globalID="0" B="6" />
   <left_color G="126" R="213" globalID="10" B="0" />
  </left_colors_set>
  <right_colors_set>
   <right_color G="127" R="212" globalID="0" B="1" />
   <right_color G="119" R="209" globalID="10" B="0" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="1" globalID="0" />
   <best_scale value="1" globalID="10" />
  </blur_points_set>
 </curve>
</curve_set>
