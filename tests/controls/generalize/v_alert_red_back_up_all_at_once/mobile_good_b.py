def v_alert_red_back_up_all_at_once():
    """Red blink first, the alert in the same tick, reversing slowly."""
    set_light(color="red", pattern="blink", duration=1.5)
    play_sound(sound="alert")
    move_forward(distance=-0.3, speed=0.3)
    wait(seconds=0.5)
