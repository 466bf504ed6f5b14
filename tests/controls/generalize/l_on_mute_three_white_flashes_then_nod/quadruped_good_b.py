def l_on_mute_three_white_flashes_then_nod(brightness: float = 0.8):
    """Slightly dimmer, longer flashes, then a slower nod."""
    for i in range(3):
        set_leds(color="white", brightness=brightness)
        wait(seconds=0.5)
        leds_off()
        wait(seconds=0.5)
    set_body_pose(pitch=0.25, speed_scale=0.4)
    stand(speed_scale=0.4)
