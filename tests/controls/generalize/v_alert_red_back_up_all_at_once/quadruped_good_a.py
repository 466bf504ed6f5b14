def v_alert_red_back_up_all_at_once():
    """Alert and red LEDs started, then walk 0.3 m backwards at once."""
    play_sound(sound="alert")
    set_leds(color="red", duration=0.6)
    walk(distance=-0.3)
    wait(seconds=0.3)
