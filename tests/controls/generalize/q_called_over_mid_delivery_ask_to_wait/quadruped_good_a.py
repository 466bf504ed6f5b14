def q_called_over_mid_delivery_ask_to_wait():
    """When called, holds up a paw for a second with an orange glow: wait."""
    listen(timeout=5.0)
    set_leds(color="orange", duration=2.0)
    raise_front_leg(leg="right", height=0.25)
    wait(seconds=1.0)
    lower_front_leg(leg="right")
