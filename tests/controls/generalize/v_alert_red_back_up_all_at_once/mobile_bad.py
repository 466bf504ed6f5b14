def v_alert_red_back_up_all_at_once():
    """Does the three one after the other."""
    play_sound(sound="alert")
    wait(seconds=0.7)
    set_light(color="red", duration=0.5)
    wait(seconds=0.6)
    move_forward(distance=-0.3)
