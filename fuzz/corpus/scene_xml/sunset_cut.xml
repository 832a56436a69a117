<!DOCTYPE SceneXML>
<scene image_width ="1024" image_height="1024">
  <curve_set nb_curves="3" >
    <!--curve 1-->
    <curve lifetime="32" nb_blur_points="2" nb_control_points="13" nb_right_colors="2"
          nb_left_colors="2">
      <control_points_set>
        <control_point y="1" x="262.5"/>
        <control_point y="18" x="281.5"/>
        <control_point y="78.1185" x="334.4401"/>
        <control_point y="128" x="331"/>
        <control_point y="186" x="327"/>
        <control_point y="244" x="273"/>
        <control_point y="265" x="248"/>
        <control_point y="286.9535" x="221.8649"/>
        <control_point y="387.5" x="103.5"/>
        <control_point y="414.5" x="81.5"/>
        <control_point y="441.1753" x="59.7646"/>
        <control_point y="491" x="30"/>
        <control_point y="545" x="-1"/>
      </control_points_set>
      <right_colors_set boundary="Neumann">
        <right_color R="127" G="127" B="127" globalID="0"/>
        <right_color R="127" G="127" B="127" globalID="40"/>
      </right_colors_set>
      <left_colors_set>
        <left_color R="0" G="0" B="0" globalID="0"/>
        <left_color R="0" G="0" B="0" globalID="40"/>
      </left_colors_set>
      <blur_points_set>
        <best_scale globalID="0" value="0"/>
        <best_scale globalID="40" value="0"/>
      </blur_points_set>
    </curve>
    <curve lifetime="32" nb_blur_points="2" nb_control_points="13" nb_right_colors="2"
          nb_left_colors="2">
      <control_points_set>
        <control_point y="1" x="262.5"/>
        <control_point y="25.6399" x="277.2059"/>
        <control_point y="76.1185" x="324.4401"/>
        <control_point y="126" x="321"/>
        <control_point y="184" x="317"/>
        <control_point y="241.6" x="259.166"/>
        <control_point y="262.6" x="234.166"/>
        <control_point y="284.5535" x="208.0309"/>
        <control_point y="373.2393" x="105.5267"/>
        <control_point y="395.6" x="83.166"/>
        <control_point y="419.6" x="59.166"/>
        <control_point y="491.5" x="11.666"/>
        <control_point y="543" x="-1"/>
      </control_points_set>
      <right_colors_set>
        <right_color R="0" G="0" B="0" globalID="0"/>
        <right_color R="0" G="0" B="0" globalID="40"/>
      </right_colors_set>
      <left_colors_set>
        <left_color R="56" G="109" B="119" globalID="0"/>
        <left_color R="113" G="139" B="141" globalID="40"/>
      </left_colors_set>
      <blur_points_set>
        <best_scale globalID="0" value="0"/>
        <best_scale globalID="40" value="0"/>
      </blur_points_set>
    </curve>
    <curve lifetime="32" nb_blur_points="2" nb_control_points="16" nb_right_colors="2"
          nb_left_colors="2">
      <control_points_set>
        <control_point y="416.5" x="62.75"/>
        <control_point y="394.5094" x="67.1481"/>
        <control_point y="355.6096" x="77.9478"/>
        <control_point y="357" x="48.75"/>
        <control_point y="358" x="27.75"/>
        <control_point y="379.5" x="27.75"/>
        <control_point y="388.5" x="20.5"/>
        <control_point y="390.2261" x="19.1095"/>
        <control_point y="348.4421" x="15.2259"/>
        <control_point y="342.5" x="34.75"/>
        <control_point y="335.5" x="57.75"/>
        <control_point y="350" x="70.25"/>
        <control_point y="366" x="72.75"/>
        <control_point y="377.9816" x="74.6221"/>
        <control_point y="402.875" x="68.8056"/>
        <control_point y="416.5" x="62.75"/>
      </control_points_set>
      <right_colors_set boundary="Neumann">
        <right_color R="127" G="127" B="127" globalID="0"/>
        <right_color R="127" G="127" B="127" globalID="50"/>
      </right_colors_set>
      <left_colors_set>
        <left_color R="0" G="0" B="0" globalID="0"/>
        <left_color R="0" G="0" B="0" globalID="50"/>
      </left_colors_set>
      <blur_points_set>
        <best_scale globalID="0" value="0"/>
        <best_scale globalID="50" value="0"/>
      </blur_points_set>
    </curve>
  </curve_set>

  <poisson_curve_set nb_curves="1">
    <!--poisson_curve 1-->
    <poisson_curve nb_control_points="10" nb_weights="2">
      <control_points_set>
        <control_point x="82.5" y="980"/>
        <control_point x="92.5" y="974"/>
        <control_point x="93.7578" y="953.1143"/>
        <control_point x="103.5" y="954"/>
        <control_point x="114.5" y="955"/>
        <control_point x="128.9103" y="939.3443"/>
        <control_point x="135" y="947"/>
        <control_point x="152.5" y="969"/>
        <control_point x="156.5" y="951"/>
        <control_point x="170.5" y="966"/>
      </control_points_set>
      <weights_set>
        <weight g="0.05" b="0.05" globalID="0" r="0.05" />
        <weight g="0.05" b="0.05" globalID="10" r="0.05" />
      </weights_set>
    </poisson_curve>
  </poisson_curve_set>

  <mesh_set nb_meshes="0">
    <!--mesh 1-->
    
  </mesh_set>
</scene>


