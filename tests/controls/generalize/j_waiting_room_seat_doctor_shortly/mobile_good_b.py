def j_waiting_room_seat_doctor_shortly():
    """Two sentences with a pause between, a soft blue light, no head movement."""
    set_light(color="blue", brightness=0.4)
    say(text="Hello everyone, could you please be seated?")
    wait(seconds=0.5)
    say(text="The doctor will be with you soon.")
    lights_off()
