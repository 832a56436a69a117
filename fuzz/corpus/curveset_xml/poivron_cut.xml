<!DOCTYPE CurveSetXML>
<curve_set image_width="512" image_height="512" nb_curves="3" >
 <curve nb_control_points="22" nb_left_colors="13" nb_right_colors="12" nb_blur_points="2" lifetime="32" >
  <control_points_set>
   <control_point x="122.3125" y="310.5" />
   <control_point x="115.3125" y="292" />
   <control_point x="114" y="286.25" />
   <control_point x="113.5" y="271.75" />
   <control_point x="113.0688770669833" y="259.2474349425157" />
   <control_point x="116.6700815064825" y="260.9754169006017" />
   <control_point x="121.5" y="240.75" />
   <control_point x="121.25" y="235.75" />
   <control_point x="120.2034418305759" y="223.5465581694241" />
   <control_point x="133" y="204.75" />
   <control_point x="142.5" y="192.25" />
   <control_point x="165.7139315064136" y="180.7208275218527" />
   <control_point x="179.5" y="179.75" />
   <control_point x="199.6141198798952" y="177.0298927436507" />
   <control_point x="233.5861026239868" y="163.8534441049595" />
   <control_point x="257.5" y="165.25" />
   <control_point x="276" y="167.75" />
   <control_point x="309.401489534914" y="179.5560732558305" />
   <control_point x="335.5" y="193.75" />
   <control_point x="340.7485188535318" y="196.6044576220962" />
   <control_point x="344.25" y="197.9375" />
   <control_point x="351.75" y="201.3125" />
  </control_points_set>
  <left_colors_set>
   <left_color G="59" R="46" globalID="0" B="181" />
   <left_color G="110" R="81" globalID="2" B="201" />
   <left_color G="121" R="112" globalID="4" B="183" />
   <left_color G="121" R="112" globalID="17" B="183" />
   <left_color G="128" R="114" globalID="19" B="177" />
   <left_color G="131" R="125" globalID="26" B="176" />
   <left_color G="136" R="129" globalID="30" B="179" />
   <left_color G="71" R="67" globalID="32" B="136" />
   <left_color G="101" R="93" globalID="56" B="148" />
   <left_color G="97" R="90" globalID="59" B="142" />
   <left_color G="96" R="90" globalID="60" B="141" />
   <left_color G="13" R="17" globalID="65" B="113" />
   <left_color G="11" R="15" globalID="70" B="112" />
  </left_colors_set>
  <right_colors_set>
   <right_color G="249" R="250" globalID="0" B="251" />
   <right_color G="255" R="249" globalID="8" B="254" />
   <right_color G="251" R="252" globalID="10" B="252" />
   <right_color G="251" R="252" globalID="11" B="252" />
   <right_color G="253" R="254" globalID="12" B="255" />
   <right_color G="255" R="255" globalID="29" B="255" />
   <right_color G="233" R="233" globalID="60" B="233" />
   <right_color G="233" R="233" globalID="61" B="233" />
   <right_color G="233" R="233" globalID="62" B="233" />
   <right_color G="233" R="233" globalID="67" B="233" />
   <right_color G="233" R="233" globalID="69" B="233" />
   <right_color G="233" R="233" globalID="70" B="233" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="0" globalID="0" />
   <best_scale value="0" globalID="70" />
  </blur_points_set>
 </curve>
 <curve nb_control_points="40" nb_left_colors="26" nb_right_colors="15" nb_blur_points="2" lifetime="32" >
  <control_points_set>
   <control_point x="122.4375" y="310.5" />
   <control_point x="129.7620525927323" y="310.7990761230759" />
   <control_point x="134.3677896612656" y="309.251138474537" />
   <control_point x="136.75" y="308.875" />
   <control_point x="139.125" y="308.5" />
   <control_point x="138" y="307.375" />
   <control_point x="136.75" y="294.625" />
   <control_point x="137.3926358449561" y="291.3389537674341" />
   <control_point x="133.599835582611" y="288.3880021352603" />
   <control_point x="132.75" y="284.875" />
   <control_point x="136.7422415330236" y="282.1820043131109" />
   <control_point x="145.25" y="288.375" />
   <control_point x="142.75" y="272.875" />
   <control_point x="148.75" y="274.375" />
   <control_point x="151.2652017535521" y="279.0771374249549" />
   <control_point x="152.25" y="281.375" />
   <control_point x="155.25" y="288.375" />
   <control_point x="157.25" y="292.875" />
   <control_point x="170.75" y="306.375" />
   <control_point x="173.5490743825784" y="309.1740743825784" />
   <control_point x="172.1763110374544" y="311.9947273933432" />
   <control_point x="173.25" y="329.875" />
   <control_point x="175.035716423116" y="335.0304523917329" />
   <control_point x="178.6081499045453" y="336.760058102029" />
   <control_point x="179.25" y="339.375" />
   <control_point x="183.8918500954547" y="342.989941897971" />
   <control_point x="177.3125993070996" y="352.7280165899275" />
   <control_point x="173.75" y="359.625" />
   <control_point x="174.25" y="366.875" />
   <control_point x="162.75" y="365.875" />
   <control_point x="156.25" y="371.875" />
   <control_point x="154.3796261109473" y="371.0601869445263" />
   <control_point x="155.75" y="363.875" />
   <control_point x="150.25" y="357.125" />
   <control_point x="138.75" y="354.375" />
   <control_point x="145.057820625327" y="349.356282501308" />
   <control_point x="142.875" y="340.625" />
   <control_point x="142.5" y="339.125" />
   <control_point x="122.1735838968885" y="340.1121366245091" />
   <control_point x="113.75" y="338.375" />
  </control_points_set>
  <left_colors_set>
   <left_color G="49" R="36" globalID="0" B="75" />
   <left_color G="55" R="27" globalID="13" B="62" />
   <left_color G="118" R="66" globalID="15" B="100" />
   <left_color G="90" R="41" globalID="17" B="68" />
   <left_color G="120" R="60" globalID="20" B="103" />
   <left_color G="106" R="48" globalID="23" B="81" />
   <left_color G="120" R="60" globalID="33" B="103" />
   <left_color G="88" R="52" globalID="37" B="85" />
   <left_color G="77" R="49" globalID="38" B="78" />
   <left_color G="78" R="40" globalID="40" B="70" />
   <left_color G="77" R="45" globalID="47" B="72" />
   <left_color G="59" R="16" globalID="57" B="44" />
   <left_color G="95" R="41" globalID="61" B="85" />
   <left_color G="97" R="35" globalID="68" B="79" />
   <left_color G="95" R="41" globalID="69" B="85" />
   <left_color G="82" R="32" globalID="74" B="70" />
   <left_color G="47" R="16" globalID="80" B="60" />
   <left_color G="47" R="16" globalID="81" B="60" />
   <left_color G="40" R="12" globalID="85" B="57" />
   <left_color G="101" R="58" globalID="92" B="85" />
   <left_color G="101" R="58" globalID="100" B="85" />
   <left_color G="72" R="32" globalID="118" B="61" />
   <left_color G="77" R="34" globalID="120" B="68" />
   <left_color G="161" R="81" globalID="122" B="132" />
   <left_color G="98" R="48" globalID="124" B="96" />
   <left_color G="156" R="75" globalID="130" B="131" />
  </left_colors_set>
  <right_colors_set>
   <right_color G="88" R="68" globalID="0" B="189" />
   <right_color G="32" R="29" globalID="37" B="166" />
   <right_color G="4" R="8" globalID="43" B="180" />
   <right_color G="116" R="101" globalID="44" B="219" />
   <right_color G="128" R="103" globalID="45" B="224" />
   <right_color G="104" R="75" globalID="55" B="213" />
   <right_color G="20" R="20" globalID="57" B="204" />
   <right_color G="20" R="20" globalID="74" B="204" />
   <right_color G="20" R="20" globalID="82" B="204" />
   <right_color G="30" R="23" globalID="84" B="157" />
   <right_color G="81" R="68" globalID="93" B="187" />
   <right_color G="37" R="27" globalID="94" B="151" />
   <right_color G="22" R="19" globalID="127" B="197" />
   <right_color G="77" R="54" globalID="129" B="193" />
   <right_color G="182" R="170" globalID="130" B="218" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="0" globalID="0" />
   <best_scale value="0" globalID="130" />
  </blur_points_set>
 </curve>
 <curve nb_control_points="22" nb_left_colors="10" nb_right_colors="12" nb_blur_points="2" lifetime="32" >
  <control_points_set>
   <control_point x="122.3125" y="310.625" />
   <control_point x="112.625" y="311.75" />
   <control_point x="98.3125" y="312.25" />
   <control_point x="97" y="300" />
   <control_point x="101.4281835997873" y="284.3723593605104" />
   <control_point x="114.9927415857341" y="277.241531850023" />
   <control_point x="110" y="267.5" />
   <control_point x="107" y="263.75" />
   <control_point x="104.5" y="262.25" />
   <control_point x="94.5" y="262.75" />
   <control_point x="82.54631887989501" y="266.1719544457293" />
   <control_point x="80.5" y="262.75" />
   <control_point x="77" y="270.25" />
   <control_point x="76.79540136278811" y="274.7729931860595" />
   <control_point x="69.19443875130327" y="292.9372719530161" />
   <control_point x="72.5" y="312" />
   <control_point x="76.3487140308028" y="324.6779118895464" />
   <control_point x="85.4423533467731" y="333.4921390927418" />
   <control_point x="103" y="338" />
   <control_point x="109.9633206721772" y="338.0404528189333" />
   <control_point x="114.5" y="338.5" />
   <control_point x="114" y="338.5" />
  </control_points_set>
  <left_colors_set>
   <left_color G="255" R="255" globalID="0" B="255" />
   <left_color G="254" R="251" globalID="16" B="255" />
   <left_color G="251" R="252" globalID="17" B="252" />
   <left_color G="251" R="252" globalID="18" B="252" />
   <left_color G="251" R="252" globalID="19" B="252" />
   <left_color G="251" R="252" globalID="20" B="252" />
   <left_color G="251" R="252" globalID="21" B="252" />
   <left_color G="254" R="255" globalID="68" B="255" />
   <left_color G="166" R="86" globalID="69" B="135" />
   <left_color G="166" R="86" globalID="70" B="135" />
  </left_colors_set>
  <right_colors_set>
   <right_color G="48" R="32" globalID="0" B="77" />
   <right_color G="49" R="35" globalID="7" B="74" />
   <right_color G="180" R="96" globalID="10" B="155" />
   <right_color G="163" R="77" globalID="15" B="139" />
   <right_color G="78" R="29" globalID="18" B="64" />
   <right_color G="38" R="35" globalID="26" B="43" />
   <right_color G="80" R="49" globalID="31" B="73" />
   <right_color G="68" R="50" globalID="44" B="67" />
   <right_color G="153" R="93" globalID="50" B="145" />
   <right_color G="166" R="86" globalID="68" B="135" />
   <right_color G="255" R="251" globalID="69" B="255" />
   <right_color G="254" R="255" globalID="70" B="255" />
  </right_colors_set>
  <blur_points_set>
   <best_scale value="0" globalID="0" />
   <best_scale value="0" globalID="70" />
  </blur_points_set>
 </curve>
</curve_set>
