def i_back_75cm_red_twice_no_sound():
    """Back up slowly in two legs (40 cm and 35 cm), then blink red for one second (two blinks)."""
    move_forward(distance=-0.4, speed=0.3)
    move_forward(distance=-0.35, speed=0.3)
    set_light(color="red", pattern="blink", duration=1.0)
    wait(seconds=1.2)
