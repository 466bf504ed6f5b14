def l_on_mute_three_white_flashes_then_nod():
    """Nods first and flashes afterwards (wrong order: flash, then nod)."""
    set_body_pose(pitch=0.3)
    set_body_pose(pitch=0.0)
    for i in range(3):
        set_leds(color="white", duration=0.3)
        wait(seconds=0.6)
