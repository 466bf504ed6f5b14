def l_on_mute_three_white_flashes_then_nod():
    """Three white flashes in silence, then one body nod."""
    for i in range(3):
        set_leds(color="white", duration=0.3)
        wait(seconds=0.6)
    set_body_pose(pitch=0.3)
    set_body_pose(pitch=0.0)
