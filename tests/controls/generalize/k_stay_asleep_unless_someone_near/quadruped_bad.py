def k_stay_asleep_unless_someone_near():
    """Gets up though nobody came (wrong: stay asleep)."""
    wait(seconds=2.0)
    stand(speed_scale=0.3)
