def b_apologise_offended(pitch: float = 0.3):
    """When they walk off, play a sad sound and bow the body low in apology."""
    wait(seconds=1.5)
    play_sound(sound="sad")
    set_body_pose(height=-0.1, pitch=pitch, speed_scale=0.4)
    wait(seconds=1.5)
    stand(speed_scale=0.4)
