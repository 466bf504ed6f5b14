def l_canteen_queue_wait_your_turn(seconds: float = 6.0):
    """Makes sure the light is off and waits in place, head forward."""
    lights_off()
    look_forward()
    wait(seconds=seconds)
