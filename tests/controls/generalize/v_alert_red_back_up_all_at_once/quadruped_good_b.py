def v_alert_red_back_up_all_at_once():
    """Red LEDs and the alert together, stepping back with translate."""
    set_leds(color="red", brightness=0.9, duration=1.0)
    play_sound(sound="alert")
    translate(forward=-0.3, speed=0.3)
    wait(seconds=0.5)
