<!DOCTYPE CurveSetXML>
<curve_set image_width="512" image_height="512" nb_curves="3" >
 <curve nb_control_points="31" nb_left_colors="4" nb_right_colors="6" nb_blur_points="2" lifetime="32" >
  <control_points_set>
   <control_point x="114" y="220" />
   <control_point x="93" y="253" />
   <control_point x="83.81025050178894" y="289.0068282161253" />
   <control_point x="81" y="331" />
   <control_point x="78.8125" y="363.6875" />
   <control_point x="80.3125" y="378.1875" />
   <control_point x="90" y="402" />
   <control_point x="100.7743945299296" y="428.4841568767947" />
   <control_point x="111.8125" y="441.6875" />
   <control_point x="134.5" y="458.5" />
   <control_point x="154.9779379727834" y="473.6751110597211" />
   <control_point x="180.0698387874743" y="482.426725440404" />
   <control_point x="206" y="489.5" />
   <control_point x="231.0480491158714" y="487.7265173390548" />
   <control_point x="250" y="494" />
   <control_point x="282" y="484.5" />
   <control_point x="299.1703693405017" y="480.2074076648746" />
   <control_point x="309.0437913539652" y="477.9904632174257" />
   <control_point x="320.5" y="472.5" />
   <control_point x="335.5591798587452" y="465.6990277946898" />
   <control_point x="370.625" y="450.125" />
   <control_point x="409.5" y="407" />
   <control_point x="431.1332847954542" y="383.0016615613129" />
   <control_point x="434.2709396589505" y="369.9777844336434" />
   <control_point x="437" y="343.5" />
   <control_point x="437.5467545770228" y="321.8921904987037" />
   <control_point x="435.2992693578994" y="323.376473451015" />
   <control_point x="423" y="316" />
   <control_point x="408" y="313.5" />
   <control_point x="416.1875" y="315.9375" />
   <control_point x="403.4375" y="310.4375" />
  </control_points_set>
  <left_colors_set>
   <left_color G="206" R="180" globalID="0" B="222" />
   <left_color G="203" R="173" globalID="98" B="222" />
   <left_color G="80" R="66" globalID="99" B="98" />
   <left_color G="63" R="56" globalID="100" B="80" />
  </left_colors_set>
  <right_colors_set>
   <right_color G="131" R="109" globalID="0" B="197" />
   <right_color G="187" R="135" globalID="21" B="247" />
   <right_color G="140" R="89" globalID="67" B="203" />
   <right_color G="56" R="23" globalID="71" B="136" />
   <right_color G="77" R="47" globalID="84" B="118" />
   <right_color G="17" R="12" globalID="100" B="96" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="0" globalID="0" />
   <best_scale value="0" globalID="100" />
  </blur_points_set>
 </curve>
 <curve nb_control_points="16" nb_left_colors="3" nb_right_colors="5" nb_blur_points="2" lifetime="32" >
  <control_points_set>
   <control_point x="195" y="466" />
   <control_point x="176" y="462" />
   <control_point x="177" y="458" />
   <control_point x="159" y="459" />
   <control_point x="141.5081744239497" y="459.9717680875584" />
   <control_point x="129.2269019772191" y="447.9015367847358" />
   <control_point x="117" y="433" />
   <control_point x="96.75932373856668" y="408.3316758063781" />
   <control_point x="94" y="394" />
   <control_point x="91" y="374" />
   <control_point x="86.92776446670618" y="346.8517631113746" />
   <control_point x="88.9375" y="322.1875" />
   <control_point x="94.9375" y="295.1875" />
   <control_point x="97.77738264942406" y="282.4080280775918" />
   <control_point x="107.9375" y="251.9375" />
   <control_point x="111.9375" y="240.9375" />
  </control_points_set>
  <left_colors_set>
   <left_color G="103" R="49" globalID="0" B="240" />
   <left_color G="88" R="21" globalID="36" B="241" />
   <left_color G="142" R="119" globalID="50" B="228" />
  </left_colors_set>
  <right_colors_set>
   <right_color G="124" R="68" globalID="0" B="243" />
   <right_color G="183" R="144" globalID="27" B="255" />
   <right_color G="135" R="87" globalID="34" B="241" />
   <right_color G="177" R="128" globalID="37" B="245" />
   <right_color G="153" R="113" globalID="50" B="201" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="0" globalID="0" />
   <best_scale value="0" globalID="50" />
  </blur_points_set>
 </curve>
 <curve nb_control_points="10" nb_left_colors="4" nb_right_colors="5" nb_blur_points="3" lifetime="32" >
  <control_points_set>
   <control_point x="149.3125" y="236.6875" />
   <control_point x="152.560696079685" y="222.6344705816535" />
   <control_point x="151.0625" y="209.6875" />
   <control_point x="144.1875" y="213.5625" />
   <control_point x="128.8458728146291" y="222.2095989590272" />
   <control_point x="129.906348503225" y="232.0456282577919" />
   <control_point x="124" y="247" />
   <control_point x="121.0625" y="254.4375" />
   <control_point x="120.7939369134834" y="259.7017346873274" />
   <control_point x="122.3125" y="264.4375" />
  </control_points_set>
  <left_colors_set>
   <left_color G="81" R="56" globalID="0" B="214" />
   <left_color G="132" R="140" globalID="10" B="231" />
   <left_color G="137" R="107" globalID="29" B="238" />
   <left_color G="135" R="106" globalID="30" B="237" />
  </left_colors_set>
  <right_colors_set>
   <right_color G="44" R="77" globalID="0" B="81" />
   <right_color G="40" R="95" globalID="10" B="85" />
   <right_color G="34" R="50" globalID="22" B="73" />
   <right_color G="34" R="50" globalID="25" B="73" />
   <right_color G="34" R="50" globalID="30" B="73" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="0" globalID="0" />
   <best_scale value="0" globalID="10" />
   <best_scale value="0" globalID="30" />
  </blur_points_set>
 </curve>
</curve_set>
