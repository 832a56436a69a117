<!DOCTYPE CurveSetXML>
<curve_set image_width="800" image_height="642" nb_curves="3" >
 <curve nb_control_points="4" nb_left_colors="2" nb_right_colors="2" nb_blur_points="2" lifetime="10" >
  <control_points_set>
   <control_point x="30" y="0.9999999999999787" />
   <control_point x="21.51930530821601" y="13.72104203767597" />
   <control_point x="25.61245154965953" y="6.775096900680921" />
   <control_point x="18" y="22.00000000000002" />
  </control_points_set>
  <left_colors_set>
   <left_color G="10" R="0" globalID="0" B="32" />
   <left_color G="16" R="1" globalID="10" B="32" />
  </left_colors_set>
  <right_colors_set>
   <right_color G="20" R="0" globalID="0" B="45" />
   <right_color G="25" R="1" globalID="10" B="49" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="1" globalID="0" />
   <best_scale value="1" globalID="10" />
  </blur_points_set>
 </curve>
 <curve nb_control_points="7" nb_left_colors="2" nb_right_colors="2" nb_blur_points="2" lifetime="10" >
  <control_points_set>
   <control_point x="52.00000000000001" y="0.9999999999999787" />
   <control_point x="45.67087980356636" y="9.438826928578203" />
   <control_point x="38.41664090587005" y="29.99999999999998" />
   <control_point x="28" y="29.99999999999998" />
   <control_point x="16.56812328633769" y="29.99999999999998" />
   <control_point x="21.29504781647634" y="27.66891393034259" />
   <control_point x="15" y="39.00000000000001" />
  </control_points_set>
  <left_colors_set>
   <left_color G="23" R="1" globalID="0" B="51" />
   <left_color G="23" R="0" globalID="20" B="49" />
  </left_colors_set>
  <right_colors_set>
   <right_color G="40" R="0" globalID="0" B="62" />
   <right_color G="45" R="5" globalID="20" B="73" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="0" globalID="0" />
   <best_scale value="2" globalID="20" />
  </blur_points_set>
 </curve>
 <curve nb_control_points="4" nb_left_colors="2" nb_right_colors="2" nb_blur_points="2" lifetime="2" >
  <control_points_set>
   <control_point x="60.49999999999999" y="0.9999999999999787" />
   <control_point x="52.56925981845628" y="14.42125261492011" />
   <control_point x="43.12458414599618" y="23.18820695180652" />
   <control_point x="35.00000000000001" y="37.00000000000001" />
  </control_points_set>
  <left_colors_set>
   <left_color G="31" R="0" globalID="0" B="55" />
   <left_color G="45" R="5" globalID="10" B="74" />
  </left_colors_set>
  <right_colors_set>
   <right_color G="38" R="6" globalID="0" B="67" />
   <right_color G="34" R="0" globalID="10" B="64" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="0" globalID="0" />
   <best_scale value="0" globalID="10" />
  </blur_points_set>
 </curve>
</curve_set>
