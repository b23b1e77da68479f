<library path="lib/libgafro_rviz_plugins">
  <class name="gafro_rviz_plugins/Point" type="gafro_rviz_plugins::PointDisplay" base_class_type="rviz::Display">
    <description>A point (gafro_msgs/PointStamped), drawn as a small sphere.</description>
    <message_type>gafro_msgs/PointStamped</message_type>
  </class>
  <class name="gafro_rviz_plugins/PointPair" type="gafro_rviz_plugins::PointPairDisplay" base_class_type="rviz::Display">
    <description>A point pair (gafro_msgs/PointPairStamped): its two points and the segment between them.</description>
    <message_type>gafro_msgs/PointPairStamped</message_type>
  </class>
  <class name="gafro_rviz_plugins/Line" type="gafro_rviz_plugins::LineDisplay" base_class_type="rviz::Display">
    <description>A line (gafro_msgs/LineStamped), drawn as a segment of chosen length centred where the camera looks.</description>
    <message_type>gafro_msgs/LineStamped</message_type>
  </class>
  <class name="gafro_rviz_plugins/Circle" type="gafro_rviz_plugins::CircleDisplay" base_class_type="rviz::Display">
    <description>A circle (gafro_msgs/CircleStamped), drawn as a ring of chosen width.</description>
    <message_type>gafro_msgs/CircleStamped</message_type>
  </class>
  <class name="gafro_rviz_plugins/Plane" type="gafro_rviz_plugins::PlaneDisplay" base_class_type="rviz::Display">
    <description>A plane (gafro_msgs/PlaneStamped), drawn as a square of chosen size centred where the camera looks.</description>
    <message_type>gafro_msgs/PlaneStamped</message_type>
  </class>
  <class name="gafro_rviz_plugins/Sphere" type="gafro_rviz_plugins::SphereDisplay" base_class_type="rviz::Display">
    <description>A sphere (gafro_msgs/SphereStamped).</description>
    <message_type>gafro_msgs/SphereStamped</message_type>
  </class>
  <class name="gafro_rviz_plugins/Multivector" type="gafro_rviz_plugins::MultivectorDisplay" base_class_type="rviz::Display">
    <description>Any multivector (gafro_msgs/MultivectorStamped): recognises the point, point pair, line, circle, plane or sphere it is and draws it; its status says what it found.</description>
    <message_type>gafro_msgs/MultivectorStamped</message_type>
  </class>
  <class name="gafro_rviz_plugins/Primitives" type="gafro_rviz_plugins::PrimitivesDisplay" base_class_type="rviz::Display">
    <description>A scene of mixed primitives (gafro_msgs/PrimitivesStamped), all drawn in one batch per kind of geometry.</description>
    <message_type>gafro_msgs/PrimitivesStamped</message_type>
  </class>
  <class name="gafro_rviz_plugins/FrameRate" type="gafro_rviz_plugins::FrameRateDisplay" base_class_type="rviz::Display">
    <description>The frames per second rviz renders, in the display's status and on a topic (std_msgs/Float32).</description>
  </class>
</library>
