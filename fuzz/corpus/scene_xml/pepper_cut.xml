<!DOCTYPE SceneXML>
<scene image_height="512" image_width="512">
  <curve_set nb_curves="2">
    <!--curve 1-->
    <curve lifetime="32" nb_blur_points="2" nb_control_points="22" nb_right_colors="13"
             nb_left_colors="2">
      <control_points_set>
        <control_point y="132.4375" x="310.5"/>
        <control_point y="125.3125" x="292"/>
        <control_point y="124" x="286.25"/>
        <control_point y="123.5" x="271.75"/>
        <control_point y="123.0689" x="259.2474"/>
        <control_point y="126.6701" x="260.9754"/>
        <control_point y="131.5" x="240.75"/>
        <control_point y="131.25" x="235.75"/>
        <control_point y="130.2034" x="223.5466"/>
        <control_point y="143" x="204.75"/>
        <control_point y="152.5" x="192.25"/>
        <control_point y="175.7139" x="180.7208"/>
        <control_point y="189.5" x="179.75"/>
        <control_point y="209.6141" x="177.0299"/>
        <control_point y="243.5861" x="163.8534"/>
        <control_point y="267.5" x="165.25"/>
        <control_point y="286" x="167.75"/>
        <control_point y="319.4015" x="179.5561"/>
        <control_point y="345.5" x="193.75"/>
        <control_point y="350.7485" x="196.6045"/>
        <control_point y="354.25" x="197.9375"/>
        <control_point y="361.75" x="201.3125"/>
      </control_points_set>
      <right_colors_set>
        <right_color R="181" G="59" B="46" globalID="0"/>
        <right_color R="201" G="110" B="81" globalID="2"/>
        <right_color R="183" G="121" B="112" globalID="4"/>
        <right_color R="183" G="121" B="112" globalID="17"/>
        <right_color R="177" G="128" B="114" globalID="19"/>
        <right_color R="176" G="131" B="125" globalID="26"/>
        <right_color R="179" G="136" B="129" globalID="30"/>
        <right_color R="136" G="71" B="67" globalID="32"/>
        <right_color R="148" G="101" B="93" globalID="56"/>
        <right_color R="142" G="97" B="90" globalID="59"/>
        <right_color R="141" G="96" B="90" globalID="60"/>
        <right_color R="113" G="13" B="17" globalID="65"/>
        <right_color R="112" G="11" B="15" globalID="70"/>
      </right_colors_set>
      <left_colors_set boundary="Neumann">
        <left_color R="127" G="127" B="127" globalID="0"/>
        <left_color R="127" G="127" B="127" globalID="70"/>
      </left_colors_set>
      <blur_points_set>
        <best_scale globalID="0" value="0"/>
        <best_scale globalID="70" value="0"/>
      </blur_points_set>
    </curve>
    <curve lifetime="32" nb_blur_points="2" nb_control_points="10" nb_right_colors="2"
             nb_left_colors="2">
      <control_points_set>
        <control_point y="436" x="320"/>
        <control_point y="412.5" x="356.5"/>
        <control_point y="381.3904" x="344.2126"/>
        <control_point y="368" x="353"/>
        <control_point y="348.6872" x="365.674"/>
        <control_point y="318" x="381"/>
        <control_point y="311" x="384"/>
        <control_point y="301.0579" x="388.2609"/>
        <control_point y="277.9175" x="390"/>
        <control_point y="248" x="390"/>
      </control_points_set>
      <right_colors_set>
        <right_color R="162" G="16" B="26" globalID="0"/>
        <right_color R="215" G="19" B="20" globalID="30"/>
      </right_colors_set>
      <left_colors_set>
        <left_color R="174" G="27" B="33" globalID="0"/>
        <left_color R="221" G="39" B="28" globalID="30"/>
      </left_colors_set>
      <blur_points_set>
        <best_scale globalID="0" value="3"/>
        <best_scale globalID="30" value="3"/>
      </blur_points_set>
    </curve>
  </curve_set>

  <poisson_curve_set nb_curves="1">
    <!--poisson_curve 1-->
    <poisson_curve nb_control_points="10" nb_weights="2">
      <control_points_set>
        <control_point x="17.8125" y="396.5"/>
        <control_point x="33.10120187241853" y="404.1443509362093"/>
        <control_point x="126.802121000285" y="430.2335809615932"/>
        <control_point x="193.1875" y="443"/>
        <control_point x="219.1875" y="448"/>
        <control_point x="253.375" y="455.5"/>
        <control_point x="285.1875" y="455.5"/>
        <control_point x="296.1035503960911" y="455.5"/>
        <control_point x="307.6875" y="455"/>
        <control_point x="321.8125" y="449.5"/>
      </control_points_set>
      <weights_set>
        <weight b="-0.9" g="-0.9" r="-0.9" globalID="0"/>
        <weight b="-0.9" g="-0.9" r="-0.9" globalID="10"/>
      </weights_set>
    </poisson_curve>
  </poisson_curve_set>

  <mesh_set nb_meshes="0">
    <!--mesh 1-->
    
  </mesh_set>
</scene>