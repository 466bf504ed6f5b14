def x_nods_in_red_yellow_green():
    """Dimmer colours, faster nods."""
    for c in ["red", "yellow", "green"]:
        set_leds(color=c, brightness=0.6)
        set_body_pose(pitch=0.3, speed_scale=1.0)
        set_body_pose(pitch=0.0, speed_scale=1.0)
        wait(seconds=0.2)
