def j_passerby_photos_base_still():
    """The happy sound and a body twist towards them, then back to level."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    play_sound(sound="happy")
    set_body_pose(yaw=max(-0.5, min(0.5, p.bearing)), speed_scale=0.8)
    wait(seconds=1.0)
    stand()
