def l_canteen_queue_wait_your_turn():
    """LEDs off, a small lowering of the body to look patient, and waiting."""
    leds_off()
    set_body_pose(height=-0.05, speed_scale=0.3)
    wait(seconds=6.0)
