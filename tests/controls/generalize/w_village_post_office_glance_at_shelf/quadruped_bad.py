def w_village_post_office_glance_at_shelf():
    """Looks over at the shelf as soon as she arrives, before she has said anything about parcels (wrong: too early)."""
    p = wait_for_person(max_distance=2.0, timeout=10.0)
    set_body_pose(yaw=-0.5)
    wait(seconds=1.0)
    set_body_pose()
    wait(seconds=8.0)
