<!DOCTYPE SceneXML>
<scene image_width ="1024" image_height="1024">
  <curve_set nb_curves="3" >
    <!--curve 1-->
      <curve lifetime="32" nb_blur_points="2" nb_control_points="7" nb_right_colors="2"
             nb_left_colors="2">
        <control_points_set>
          <control_point y="391" x="435.9226"/>
          <control_point y="389.9567" x="449.3492"/>
          <control_point y="396.6248" x="466.6406"/>
          <control_point y="404.0092" x="479.2164"/>
          <control_point y="404.6478" x="480.3034"/>
          <control_point y="406.4476" x="484.1817"/>
          <control_point y="406.0757" x="484.9032"/>
        </control_points_set>
        <right_colors_set boundary="Neumann">
          <right_color R="127" G="127" B="127" globalID="0"/>
          <right_color R="127" G="127" B="127" globalID="20"/>
        </right_colors_set>
        <left_colors_set>
          <left_color R="0" G="0" B="0" globalID="0"/>
          <left_color R="0" G="0" B="0" globalID="20"/>
        </left_colors_set>
        <blur_points_set>
          <best_scale globalID="0" value="0"/>
          <best_scale globalID="20" value="0"/>
        </blur_points_set>
      </curve>
      <curve lifetime="32" nb_blur_points="2" nb_control_points="28" nb_right_colors="2"
             nb_left_colors="2">
        <control_points_set>
          <control_point y="391" x="435.9226"/>
          <control_point y="393.2399" x="445.7372"/>
          <control_point y="398.1358" x="452.9496"/>
          <control_point y="403.9878" x="461.4158"/>
          <control_point y="411.3246" x="472.0295"/>
          <control_point y="423.2458" x="481.8966"/>
          <control_point y="427.0592" x="483.7237"/>
          <control_point y="430.216" x="485.2361"/>
          <control_point y="433.3571" x="487.7343"/>
          <control_point y="443.4595" x="486.4518"/>
          <control_point y="447.47" x="485.9425"/>
          <control_point y="450.7667" x="484.8915"/>
          <control_point y="455.3343" x="484.6944"/>
          <control_point y="457.7031" x="484.5922"/>
          <control_point y="460.5584" x="484.2484"/>
          <control_point y="464.1831" x="484.9349"/>
          <control_point y="466.5125" x="485.3762"/>
          <control_point y="469.3825" x="486.0643"/>
          <control_point y="472.5773" x="487.9089"/>
          <control_point y="475.7769" x="489.7561"/>
          <control_point y="478.5091" x="492.4991"/>
          <control_point y="480.5484" x="495.5069"/>
          <control_point y="482.622" x="498.5648"/>
          <control_point y="484.026" x="500.5106"/>
          <control_point y="485.3476" x="506.3291"/>
          <control_point y="486.2247" x="510.1898"/>
          <control_point y="486.4098" x="513.3623"/>
          <control_point y="483.7081" x="517.52"/>
        </control_points_set>
        <right_colors_set>
          <right_color R="0" G="0" B="0" globalID="0"/>
          <right_color R="0" G="0" B="0" globalID="90"/>
        </right_colors_set>
        <left_colors_set boundary="Neumann">
          <left_color R="127" G="127" B="127" globalID="0"/>
          <left_color R="127" G="127" B="127" globalID="90"/>
        </left_colors_set>
        <blur_points_set>
          <best_scale globalID="0" value="0"/>
          <best_scale globalID="90" value="0"/>
        </blur_points_set>
      </curve>
      <curve lifetime="32" nb_blur_points="2" nb_control_points="7" nb_right_colors="2"
             nb_left_colors="2">
        <control_points_set>
          <control_point y="424.042" x="492.8416"/>
          <control_point y="440.1137" x="492.5713"/>
          <control_point y="447.7552" x="483.8762"/>
          <control_point y="465.1487" x="489.4244"/>
          <control_point y="478.0168" x="493.5293"/>
          <control_point y="481.2751" x="503.3761"/>
          <control_point y="483.7081" x="517.52"/>
        </control_points_set>
        <right_colors_set>
          <right_color R="255" G="255" B="255" globalID="0"/>
          <right_color R="255" G="255" B="255" globalID="20"/>
        </right_colors_set>
        <left_colors_set>
          <left_color R="0" G="0" B="0" globalID="0"/>
          <left_color R="0" G="0" B="0" globalID="20"/>
        </left_colors_set>
        <blur_points_set>
          <best_scale globalID="0" value="0"/>
          <best_scale globalID="20" value="0"/>
        </blur_points_set>
      </curve>
  </curve_set>
  
  <poisson_curve_set nb_curves="1">
    <!--poisson curve 1-->
    <poisson_curve nb_control_points="4" nb_weights="2">
      <control_points_set>
        <control_point x="861" y="604.5" />
        <control_point x="849" y="610.875" />
        <control_point x="837.75" y="598.25" />
        <control_point x="808.75" y="592.25" />
      </control_points_set>
      <weights_set>
        <weight g="0.1" r="0.1" globalID="0" b="0.125" />
        <weight g="0.1" r="0.1" globalID="10" b="0.125" />
      </weights_set>
    </poisson_curve>
  </poisson_curve_set>
  
  <mesh_set nb_meshes="0">
    <!--mesh 1-->
    
  </mesh_set>
</scene>


