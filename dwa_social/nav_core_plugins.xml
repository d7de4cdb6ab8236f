<library path="lib/libdwa_social_nav_core">
  <class name="dwa_social/DWASocialPlannerROS" type="dwa_social::DWASocialPlannerROS"
         base_class_type="nav_core::BaseLocalPlanner">
    <description>
      The dwa_social DWA core (Fox's dynamic window with braking admissibility, social cost swept over
      the trajectory) as a move_base local planner. Thin adapter: reads costmap_2d's char map in place.
    </description>
  </class>
</library>
