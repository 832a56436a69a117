<!DOCTYPE SceneXML>
<scene image_height="1024" image_width="1024">
  <curve_set nb_curves="3">
    <!--curve 1-->
    <curve nb_control_points="10" nb_right_colors="4" nb_left_colors="4" nb_blur_points="2" lifetime="32" >
      <control_points_set>
        <control_point y="506.75" x="219.75" />
        <control_point y="498" x="225.75" />
        <control_point y="483.124776271827" x="242.1522171900479" />
        <control_point y="477.5" x="253" />
        <control_point y="474" x="259.75" />
        <control_point y="466.7360899181155" x="284.4752670317444" />
        <control_point y="466" x="293.75" />
        <control_point y="464.75" x="309.5" />
        <control_point y="463.25" x="342.5" />
        <control_point y="472.5" x="359.5" />
      </control_points_set>
      <right_colors_set>
        <right_color G="157" B="230" globalID="0" R="97" />
        <right_color G="150" B="230" globalID="13" R="88" />
        <right_color G="199" B="234" globalID="19" R="165" />
        <right_color G="144" B="227" globalID="30" R="78" />
      </right_colors_set>
      <left_colors_set>
        <left_color G="153" B="231" globalID="0" R="85" />
        <left_color G="144" B="232" globalID="7" R="44" />
        <left_color G="154" B="233" globalID="21" R="69" />
        <left_color G="150" B="224" globalID="30" R="108" />
      </left_colors_set>
      <blur_points_set>
        <best_scale value="0" globalID="0" />
        <best_scale value="0" globalID="30" />
      </blur_points_set>
    </curve>
    <curve nb_control_points="13" nb_right_colors="5" nb_left_colors="8" nb_blur_points="2" lifetime="32" >
      <control_points_set>
        <control_point y="744" x="272" />
        <control_point y="744.75" x="281" />
        <control_point y="752.25" x="290.75" />
        <control_point y="755.5" x="302.125" />
        <control_point y="762.5396579554594" x="326.7638028441079" />
        <control_point y="762.7755965116078" x="361.0226139535689" />
        <control_point y="756.5" x="386.125" />
        <control_point y="751.7506488342657" x="405.1224046629374" />
        <control_point y="738.976654216273" x="426.3307387120393" />
        <control_point y="726" x="441" />
        <control_point y="712.380773751573" x="456.3956470634392" />
        <control_point y="693" x="476.375" />
        <control_point y="678.5" x="482" />
      </control_points_set>
      <right_colors_set>
        <right_color G="184" B="226" globalID="0" R="82" />
        <right_color G="177" B="228" globalID="13" R="106" />
        <right_color G="249" B="232" globalID="14" R="254" />
        <right_color G="162" B="234" globalID="19" R="0" />
        <right_color G="175" B="229" globalID="40" R="80" />
      </right_colors_set>
      <left_colors_set>
        <left_color G="202" B="231" globalID="0" R="211" />
        <left_color G="224" B="194" globalID="13" R="254" />
        <left_color G="254" B="255" globalID="14" R="253" />
        <left_color G="254" B="255" globalID="14" R="253" />
        <left_color G="219" B="229" globalID="16" R="244" />
        <left_color G="187" B="236" globalID="17" R="192" />
        <left_color G="180" B="233" globalID="29" R="136" />
        <left_color G="177" B="240" globalID="40" R="129" />
      </left_colors_set>
      <blur_points_set>
        <best_scale value="0" globalID="0" />
        <best_scale value="0" globalID="40" />
      </blur_points_set>
    </curve>
    <curve nb_control_points="10" nb_right_colors="4" nb_left_colors="2" nb_blur_points="2" lifetime="32" >
      <control_points_set>
        <control_point y="550.5" x="183.25" />
        <control_point y="561" x="176.25" />
        <control_point y="604.0313635321905" x="173.0812597313306" />
        <control_point y="623.5" x="174.75" />
        <control_point y="641" x="176.25" />
        <control_point y="661.1669222927939" x="182.4584611463969" />
        <control_point y="674.75" x="189.25" />
        <control_point y="690.75" x="197.25" />
        <control_point y="700.5" x="203.25" />
        <control_point y="713" x="214" />
      </control_points_set>
      <right_colors_set>
        <right_color G="154" B="233" globalID="0" R="81" />
        <right_color G="170" B="228" globalID="14" R="50" />
        <right_color G="166" B="227" globalID="22" R="2" />
        <right_color G="155" B="228" globalID="30" R="60" />
      </right_colors_set>
      <left_colors_set>
        <left_color G="149" B="229" globalID="0" R="80" />
        <left_color G="181" B="236" globalID="30" R="124" />
      </left_colors_set>
      <blur_points_set>
        <best_scale value="0" globalID="0" />
        <best_scale value="0" globalID="30" />
      </blur_points_set>
    </curve>
  </curve_set>
  
  <poisson_curve_set nb_poisson_curves="0">
  </poisson_curve_set>
  
  <mesh_set nb_meshes="1">
    <!--mesh 1-->
    <mesh nb_cols="1" nb_rows="3" nb_positions ="8" nb_colors="8" normalized="1">
      <position_set>
        <position x="0.000000" y="0.000000"/>
        <position x="1.0" y="0.000000"/>

        <position x="0.0" y="0.1667"/>
        <position x="1.0" y="0.1667"/>

        <position x="0.0" y="0.85544922"/>
        <position x="1.0" y="0.85544922"/>

        <position x="0.0" y="1.000000"/>
        <position x="1.0" y="1.000000"/>
     </position_set>

      <color_set>
        <color R="7" G="138" B="223"/>
        <color R="0" G="126" B="217"/>

        <color R="6" G="139" B="222"/>
        <color R="0" G="125" B="217"/>

        <color R="148" G="194" B="240"/>
        <color R="127" G="181" B="239"/>

        <color R="149" G="193" B="240"/>
        <color R="135" G="184" B="240"/>
      </color_set>
    </mesh>
  </mesh_set>
</scene>