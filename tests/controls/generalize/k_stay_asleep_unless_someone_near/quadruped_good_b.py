def k_stay_asleep_unless_someone_near():
    """Checks for a while and only gets up if someone is close."""
    for i in range(12):
        p = nearest_person()
        if p is not None and p.distance <= 2.5:
            set_leds(color="white", brightness=0.5)
            stand(speed_scale=0.3)
            return
        wait(seconds=0.5)
